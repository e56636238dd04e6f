#include "sim/RouteFollower.h"

#include <glm/geometric.hpp>

#include <array>
#include <utility>

namespace feint::sim {

RouteFollower::RouteFollower(const world::Route& route, const glm::vec2& scene_forward,
                             float reach_m)
    : m_route(route), m_forward(glm::normalize(scene_forward)), m_reach_m(reach_m) {}

std::optional<world::Command> RouteFollower::update(const glm::vec2& position) {
    const std::size_t waypoint = m_next;
    // A waypoint is passed when the avatar is within reach of it, or beyond it along the leg
    // that leads to it (an avatar that drifts sideways must not turn back for it).
    while (!finished()) {
        const glm::vec2 target = m_route.waypoints[m_next];
        bool passed = glm::distance(position, target) <= m_reach_m;
        if (!passed && m_next > 0) {
            const glm::vec2 from = m_route.waypoints[m_next - 1];
            const glm::vec2 leg = target - from;
            const float len2 = glm::dot(leg, leg);
            passed = len2 > 0.0f && glm::dot(position - from, leg) / len2 >= 1.0f;
        }
        if (!passed) {
            break;
        }
        ++m_next;
    }
    if (finished()) {
        return std::nullopt;
    }
    if (m_next != waypoint) {
        m_held.reset();  // a new leg: choose afresh
    }
    const glm::vec2 heading = m_route.waypoints[m_next] - position;
    const glm::vec2 left{m_forward.y, -m_forward.x};
    const std::array<std::pair<world::Command, glm::vec2>, 4> options = {{
        {world::Command::Forward, m_forward},
        {world::Command::Back, -m_forward},
        {world::Command::Left, left},
        {world::Command::Right, -left},
    }};
    world::Command best = world::Command::Forward;
    float best_dot = -1e30f;
    float held_dot = -1e30f;
    for (const auto& [command, direction] : options) {
        const float d = glm::dot(direction, heading);
        if (d > best_dot) {
            best_dot = d;
            best = command;
        }
        if (m_held && command == *m_held) {
            held_dot = d;
        }
    }
    // Hysteresis: near a diagonal two commands are almost as good, and an avatar that sways
    // or overshoots would flip between them at every step. The held command stays while it is
    // within kSwitchMargin of the heading's best.
    const float length = glm::length(heading);
    if (m_held && held_dot >= best_dot - kSwitchMargin * length) {
        return *m_held;
    }
    m_held = best;
    ++m_switches;
    return best;
}

}  // namespace feint::sim
