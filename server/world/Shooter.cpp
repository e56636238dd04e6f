#include "world/Shooter.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace feint::world {

Shooter::Shooter(ShooterSettings settings) : m_settings(settings), m_rng(settings.seed) {}

std::optional<RocketHandle> Shooter::update(World& world, AvatarHandle target) {
    const double now = world.time();
    if (m_in_flight) {
        if (world.rocketsAlive(m_settings.shooter_id) > 0) {
            return std::nullopt;
        }
        m_in_flight = false;
        m_ready_s = now + m_settings.reload_s;
    }
    if (now < m_ready_s) {
        return std::nullopt;
    }
    const std::optional<glm::vec3> aim = world.partCenterAt(target, m_settings.aim_part, now);
    if (!aim) {
        return std::nullopt;
    }
    const int first = static_cast<int>(m_rng() % 18U);
    for (int i = 0; i < 18; ++i) {
        const double yaw = glm::radians(20.0 * ((first + i) % 18));
        const glm::vec3 origin(aim->x + static_cast<float>(m_settings.distance_m * std::sin(yaw)),
                               static_cast<float>(m_settings.eye_height_m),
                               aim->z + static_cast<float>(m_settings.distance_m * std::cos(yaw)));
        if (world.scene().firstContact(origin, *aim, now)) {
            continue;  // a wall in the way: a person would step elsewhere
        }
        const glm::vec3 to = *aim - origin;
        const float length = glm::length(to);
        if (length <= 0.0f) {
            continue;
        }
        const glm::vec3 velocity = to / length * static_cast<float>(m_settings.speed_mps);
        // Long enough to pass the aim point well: a missed rocket flies on, then expires.
        const double lifetime_s = 2.0 * length / m_settings.speed_mps + 0.5;
        const auto rocket = world.launchRocket(origin, velocity, lifetime_s, m_settings.shooter_id);
        if (rocket) {
            ++m_fired;
            m_in_flight = true;
        }
        return rocket;
    }
    ++m_blocked;
    m_ready_s = now + m_settings.reload_s;
    return std::nullopt;
}

}  // namespace feint::world
