#include "net/Interest.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::net {

void Interest::holdAll(const std::vector<std::optional<glm::vec2>>& positions) {
    m_centre.reset();
    m_last_update_s = -1.0;  // the keyframe and the far list after it are not the stream's rate
    m_bytes = 0;
    m_held.assign(positions.size(), 0);
    m_count = 0;
    for (std::size_t id = 0; id < positions.size(); ++id) {
        if (positions[id]) {
            m_held[id] = 1;
            ++m_count;
        }
    }
}

InterestChange Interest::update(const std::vector<std::optional<glm::vec2>>& positions,
                                const std::optional<glm::vec2>& centre, const InterestRules& rules,
                                double now_s) {
    m_centre = centre;
    if (m_cap == 0 || rules.budget_bytes_per_s <= 0.0) {
        m_cap = rules.max_avatars;
    }
    if (rules.budget_bytes_per_s > 0.0 && m_last_update_s >= 0.0 && now_s > m_last_update_s) {
        // Smoothed over about a second: a tick's burst of rockets does not narrow it at once.
        const double dt = now_s - m_last_update_s;
        const double a = std::min(1.0, dt / 1.0);
        m_rate += a * (static_cast<double>(m_bytes) / dt - m_rate);
        const double budget = rules.budget_bytes_per_s;
        if (m_rate > budget) {
            m_cap =
                std::max(kInterestMinAvatars,
                         static_cast<std::size_t>(static_cast<double>(m_cap) * budget / m_rate));
        } else if (m_rate < 0.8 * budget) {
            m_cap = std::min(rules.max_avatars, m_cap + std::max<std::size_t>(1, m_cap / 8));
        }
    }
    m_bytes = 0;
    m_last_update_s = now_s;
    // The avatars near enough, nearest first: those it holds stay until beyond keep_m.
    struct Near {
        float distance2;
        protocol::AvatarId id;
    };
    std::vector<Near> near;
    const float radius2 = static_cast<float>(rules.radius_m * rules.radius_m);
    const float keep2 = static_cast<float>(rules.keep_m * rules.keep_m);
    for (std::size_t id = 0; id < positions.size(); ++id) {
        if (!positions[id]) {
            continue;
        }
        const auto a = static_cast<protocol::AvatarId>(id);
        const glm::vec2 d = centre ? *positions[id] - *centre : glm::vec2(0.0f);
        const float d2 = glm::dot(d, d);
        if (d2 <= radius2 || (holds(a) && d2 <= keep2)) {
            near.push_back({d2, a});
        }
    }
    if (centre && near.size() > m_cap) {  // no centre: the whole room
        const auto nearer = [](const Near& x, const Near& y) {
            return x.distance2 < y.distance2 || (x.distance2 == y.distance2 && x.id < y.id);
        };
        std::nth_element(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(m_cap),
                         near.end(), nearer);
        near.resize(m_cap);
    }
    std::vector<char> in(positions.size(), 0);
    float farthest2 = 0.0f;
    for (const Near& n : near) {
        in[n.id] = 1;
        farthest2 = std::max(farthest2, n.distance2);
    }
    constexpr double kRocketMarginM = 5.0;
    m_reach = std::min(rules.keep_m, std::sqrt(static_cast<double>(farthest2)) + kRocketMarginM);
    InterestChange change;
    m_held.resize(std::max(m_held.size(), positions.size()), 0);
    for (std::size_t id = 0; id < positions.size(); ++id) {
        const auto a = static_cast<protocol::AvatarId>(id);
        if (in[id] != 0 && m_held[id] == 0) {
            change.entered.push_back(a);
        } else if (in[id] == 0 && m_held[id] != 0 && positions[id]) {
            change.far.push_back(a);
        }
        if (positions[id]) {
            m_held[id] = in[id];
        }
    }
    m_count = static_cast<std::size_t>(std::count(m_held.begin(), m_held.end(), 1));
    return change;
}

void Interest::drop(protocol::AvatarId id) {
    if (holds(id)) {
        m_held[id] = 0;
        --m_count;
    }
}

void Interest::holdRockets(const std::vector<protocol::RocketId>& in_flight) {
    m_rockets.clear();
    m_rockets.insert(in_flight.begin(), in_flight.end());
}

bool Interest::takesLaunch(const protocol::RocketLaunched& launch, protocol::PlayerId player) {
    bool near = !m_centre || (player != 0 && launch.shooter == player);
    if (!near) {
        // The nearest point of its flight on the ground, from here to where it expires.
        const glm::vec2 from(launch.position_m.x, launch.position_m.z);
        const glm::vec2 way = glm::vec2(launch.velocity_mps.x, launch.velocity_mps.z) *
                              (static_cast<float>(launch.life_ms) / 1000.0f);
        const float length2 = glm::dot(way, way);
        const float along = length2 > 0.0f
                                ? std::clamp(glm::dot(*m_centre - from, way) / length2, 0.0f, 1.0f)
                                : 0.0f;
        const glm::vec2 d = from + along * way - *m_centre;
        near = glm::dot(d, d) <= static_cast<float>(m_reach * m_reach);
    }
    if (near) {
        m_rockets.insert(launch.rocket);
    }
    return near;
}

bool Interest::takesEnd(protocol::RocketId rocket) {
    return m_rockets.erase(rocket) != 0;
}

VersionedTick forInterest(const VersionedTick& tick, Interest& interest,
                          const InterestChange& change,
                          const std::vector<protocol::AvatarSpawned>& entered_spawns,
                          const std::vector<protocol::SegmentEvent>& entered_segments,
                          protocol::PlayerId player) {
    // What the client held before this tick's events and still holds: the entered ones come
    // whole in their spawn, the far ones are dropped.
    const auto known = [&](protocol::AvatarId a) {
        return interest.holds(a) &&
               !std::binary_search(change.entered.begin(), change.entered.end(), a);
    };
    const auto keep = [&](auto& list, auto avatar_of) {
        list.erase(std::remove_if(list.begin(), list.end(),
                                  [&](const auto& item) { return !known(avatar_of(item)); }),
                   list.end());
    };
    VersionedTick out = tick;
    if (out.continuations) {
        keep(out.continuations->continuations,
             [](const protocol::SegmentContinuation& c) { return c.avatar; });
        if (out.continuations->continuations.empty()) {
            out.continuations.reset();
        }
    }
    if (out.rockets) {
        auto& launched = out.rockets->launched;
        launched.erase(std::remove_if(launched.begin(), launched.end(),
                                      [&](const protocol::RocketLaunched& l) {
                                          return !interest.takesLaunch(l, player);
                                      }),
                       launched.end());
        auto& ended = out.rockets->ended;
        ended.erase(std::remove_if(ended.begin(), ended.end(),
                                   [&](const protocol::RocketEnded& e) {
                                       return !interest.takesEnd(e.rocket);
                                   }),
                    ended.end());
        keep(out.rockets->health, [](const protocol::HealthChanged& h) { return h.avatar; });
        if (out.rockets->launched.empty() && out.rockets->ended.empty() &&
            out.rockets->health.empty()) {
            out.rockets.reset();
        }
    }
    protocol::Events& e = out.events;
    keep(e.spawned, [](const protocol::AvatarSpawned& a) { return a.avatar; });
    keep(e.segments, [](const protocol::SegmentEvent& s) { return s.avatar; });
    keep(e.health, [](const protocol::HealthChanged& h) { return h.avatar; });
    keep(e.knockouts, [](const protocol::KnockedOut& k) { return k.avatar; });
    keep(e.removed, [](protocol::AvatarId a) { return a; });
    for (const protocol::AvatarId a : e.removed) {
        interest.drop(a);
    }
    e.spawned.insert(e.spawned.end(), entered_spawns.begin(), entered_spawns.end());
    e.segments.insert(e.segments.end(), entered_segments.begin(), entered_segments.end());
    e.far = change.far;
    return out;
}

}  // namespace feint::net
