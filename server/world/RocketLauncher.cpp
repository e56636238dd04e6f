#include "world/RocketLauncher.h"

#include "core/RandomRockets.h"

#include <algorithm>

namespace feint::world {

RocketLauncher::RocketLauncher(RocketLauncherSettings settings)
    : m_settings(settings), m_rng(settings.seed) {
    if (m_settings.stagger) {
        const double part = std::uniform_real_distribution<double>(0.0, 1.0)(m_rng);
        m_last_launch_s = (part - 1.0) * m_settings.min_interval_s;
    }
}

std::optional<RocketAim> RocketLauncher::aim(const World& world, AvatarHandle target,
                                             double yaw_deg, double pitch_deg) const {
    // The launch point lies dist from the aim point, so the flight time is fixed: dist / r.
    const double flight_s = m_settings.dist_m / m_settings.speed_mps;
    const double arrival = world.time() + flight_s;
    const std::optional<glm::vec3> p =
        world.partCenterAt(target, m_settings.aim_part, m_settings.lead ? arrival : world.time());
    if (!p) {
        return std::nullopt;
    }
    // From the aim point towards the launch point; yaw 0 is +Z, as motion::Placement.
    const glm::vec3 dir = core::launchOffset({yaw_deg, pitch_deg});
    RocketAim out;
    out.target = *p;
    out.origin = *p + dir * static_cast<float>(m_settings.dist_m);
    out.velocity = -dir * static_cast<float>(m_settings.speed_mps);
    out.arrival_time_s = arrival;
    return out;
}

std::optional<RocketHandle> RocketLauncher::update(World& world, AvatarHandle target) {
    if (world.avatar(target) == nullptr) {
        return std::nullopt;
    }
    if (world.time() - m_last_launch_s < m_settings.min_interval_s - 1e-9) {
        return std::nullopt;
    }
    if (world.rocketsAlive(m_settings.shooter) >= m_settings.max_alive) {
        return std::nullopt;
    }
    if (m_settings.max_alive_each > 0) {
        m_own.erase(std::remove_if(m_own.begin(), m_own.end(),
                                   [&](RocketHandle h) { return world.rocket(h) == nullptr; }),
                    m_own.end());
        if (static_cast<int>(m_own.size()) >= m_settings.max_alive_each) {
            return std::nullopt;
        }
    }
    const core::LaunchDirection d = core::drawLaunchDirection(m_rng, m_settings.pitch_deg);
    const std::optional<RocketAim> a = aim(world, target, d.yaw_deg, d.pitch_deg);
    if (!a) {
        return std::nullopt;
    }
    const double flight_s = m_settings.dist_m / m_settings.speed_mps;
    const double lifetime = m_settings.lifetime_s > 0.0 ? m_settings.lifetime_s : 2.0 * flight_s;
    const std::optional<RocketHandle> h =
        world.launchRocket(a->origin, a->velocity, lifetime, m_settings.shooter, target);
    if (h) {
        m_last_launch_s = world.time();
        ++m_launched;
        if (m_settings.max_alive_each > 0) {
            m_own.push_back(*h);
        }
    }
    return h;
}

}  // namespace feint::world
