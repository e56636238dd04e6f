#pragma once

#include "world/Command.h"
#include "world/Route.h"

#include <glm/vec2.hpp>

#include <cstddef>
#include <optional>

namespace feint::sim {

/// The thesis' maze runs (6.2.3) had a person steer along a fixed route with the four commands;
/// this follower does it by script: it heads for the route's next waypoint and gives the one of
/// the four commands (relative to the scene's forward) closest to that heading, moving on to the
/// following waypoint once the avatar is within `reach_m` of it. Near a diagonal it keeps the
/// command it gives unless another is better by kSwitchMargin of the heading (about 15
/// degrees), so that a swaying or overshooting avatar does not flip between two commands.
class RouteFollower {
  public:
    RouteFollower(const world::Route& route, const glm::vec2& scene_forward, float reach_m = 0.75f);

    /// The command for an avatar at a ground position (x, z); none once the route is done.
    std::optional<world::Command> update(const glm::vec2& position);
    bool finished() const { return m_next >= m_route.waypoints.size(); }
    std::size_t nextWaypoint() const { return m_next; }
    /// How often the command given changed (the first one included).
    int switches() const { return m_switches; }

    /// A held command stays while it is within this share of the heading's length of the best
    /// one's (sin 15 degrees: the best one must be 15 degrees nearer the heading to take over).
    static constexpr float kSwitchMargin = 0.26f;

  private:
    world::Route m_route;
    glm::vec2 m_forward;
    float m_reach_m;
    std::size_t m_next = 0;
    std::optional<world::Command> m_held;
    int m_switches = 0;
};

}  // namespace feint::sim
