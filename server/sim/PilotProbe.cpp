#include "sim/PilotProbe.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace feint::sim {
namespace {

/// Walking on: at least this fast (m/s; the library walks at 0.95)...
constexpr float kWalkingSpeedMps = 0.7f;
/// ...and within this angle of the direction (cosine of 15 degrees).
constexpr float kWalkingCos = 0.966f;

}  // namespace

PilotProbe::PilotProbe(const Settings& settings, const motion::MotionGraph& graph, glm::vec2 first,
                       glm::vec2 centre)
    : m_settings(settings),
      m_graph(graph),
      m_direction(glm::normalize(first)),
      m_centre(centre),
      m_rng(settings.seed) {}

void PilotProbe::beforeTick(Simulation& sim, world::AvatarHandle avatar) {
    const double now = sim.world().time();
    if (!m_started) {
        m_started = true;
        m_last_piece = sim.world().avatar(avatar)->segments.back().clip;
        sim.setCommandDirection(avatar, m_direction);
        return;
    }
    // Where the avatar stands now, kept for steady_s: it walks on when the way made over that
    // time is along the direction, at the walking speed.
    const glm::vec2 here = sim.placementOf(avatar)->position;
    m_track.push_back({now, here});
    while (m_track.size() > 2 && m_track[1].first <= now - m_settings.steady_s) {
        m_track.pop_front();
    }
    if (m_state == State::Settling && now - m_track.front().first >= m_settings.steady_s - 1e-9) {
        const glm::vec2 velocity =
            (here - m_track.front().second) / static_cast<float>(now - m_track.front().first);
        if (glm::length(velocity) >= kWalkingSpeedMps &&
            glm::dot(velocity, m_direction) >= kWalkingCos * glm::length(velocity)) {
            std::uniform_real_distribution<double> wait(0.0, m_settings.max_wait_s);
            m_command_s = now + wait(m_rng);
            m_state = State::Waiting;
        }
    }
    if (m_state == State::Waiting && now >= m_command_s) {
        m_old_direction = m_direction;
        if (m_round % 2 == 0) {
            m_direction = -m_direction;
        } else {
            // A quarter turn to the side of the field's centre, so the pilot stays in the field.
            const glm::vec2 left{m_direction.y, -m_direction.x};
            const glm::vec2 to_centre = m_centre - sim.placementOf(avatar)->position;
            m_direction = glm::dot(left, to_centre) >= 0.0f ? left : -left;
        }
        sim.setCommandDirection(avatar, m_direction);
        m_command_s = now;
        m_state = State::Measuring;
    }
    if (m_state == State::Measuring && now - m_command_s > m_settings.timeout_s) {
        record(m_settings.timeout_s);
    }
}

void PilotProbe::afterTick(Simulation& sim, world::AvatarHandle avatar) {
    const motion::MotionLibrary& source = m_graph.source();
    const world::Avatar* a = sim.world().avatar(avatar);
    for (const world::WorldEvent& e : sim.events()) {
        if (e.kind != world::WorldEventKind::SegmentAppended || e.avatar != avatar) {
            continue;
        }
        const bool goes_on = m_graph.continues(m_last_piece, e.clip);
        m_last_piece = e.clip;
        if (goes_on) {
            continue;  // the same clip plays on: nothing new starts
        }
        // How the clip started here moves the avatar, from the frame it enters at to its end
        // (as authored, whichever exit the avatar then takes): its mean velocity on the ground.
        const motion::PieceSource& piece = m_graph.piece(e.clip);
        const motion::Clip& clip = source.clip(piece.clip);
        const motion::Placement& entry = clip.ground[static_cast<std::size_t>(piece.first_frame)];
        const int last = source.advanceFrames(piece.clip);
        const motion::Placement rel = entry.relativeOf(clip.ground[static_cast<std::size_t>(last)]);
        const float seconds =
            static_cast<float>(std::max(1, last - piece.first_frame)) / source.fps();
        const auto segment = std::find_if(a->segments.begin(), a->segments.end(),
                                          [&](const motion::MotionSegment& s) {
                                              return s.clip == e.clip && s.start_time_s == e.time_s;
                                          });
        if (segment == a->segments.end()) {
            continue;
        }
        const glm::vec3 moved = segment->placement.rotate({rel.position.x, 0.0f, rel.position.y});
        const glm::vec2 velocity = glm::vec2(moved.x, moved.z) / seconds;
        const auto walksOn = [&](const glm::vec2& direction) {
            return glm::length(velocity) >= kWalkingSpeedMps &&
                   glm::dot(velocity, direction) >= kWalkingCos * glm::length(velocity);
        };
        if (m_state == State::Measuring && !walksOn(m_old_direction)) {
            record(e.time_s - m_command_s);
        }
    }
}

void PilotProbe::record(double seconds) {
    (m_round % 2 == 0 ? m_reversals : m_turns).push_back(seconds);
    ++m_round;
    m_state = State::Settling;
    m_track.clear();
}

}  // namespace feint::sim
