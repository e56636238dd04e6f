#include "sim/RouteFollower.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace feint;

namespace {

world::Route diagonal() {
    world::Route r;
    r.name = "diagonal";
    r.waypoints = {{0.0f, 0.0f}, {10.0f, 10.0f}};
    return r;
}

}  // namespace

TEST_CASE("RouteFollower: an avatar swaying across a diagonal keeps one command") {
    // The scene's forward is +z; the leg to (10, 10) runs at 45 degrees between Forward and
    // Left (+x is the left of +z). An avatar swaying a few centimetres either side of the
    // diagonal would make the closest command flip at every step.
    sim::RouteFollower follower(diagonal(), {0.0f, 1.0f});
    follower.update({0.0f, 0.0f});
    const int first = follower.switches();
    for (int k = 0; k < 40; ++k) {
        const float along = 0.2f * static_cast<float>(k) + 0.5f;
        const float sway = (k % 2 == 0 ? 0.05f : -0.05f);
        const auto command = follower.update({along + sway, along - sway});
        REQUIRE(command.has_value());
    }
    CHECK(follower.switches() == first);
}

TEST_CASE("RouteFollower: a heading clearly off the held command takes the better one") {
    world::Route r;
    r.name = "square";
    r.waypoints = {{0.0f, 0.0f}, {0.0f, 10.0f}};
    sim::RouteFollower follower(r, {0.0f, 1.0f});
    CHECK(follower.update({0.0f, 0.0f}) == world::Command::Forward);
    // Pushed 6 m to the side, 2 m short of it, the waypoint lies 72 degrees off forward: Right
    // wins by more than the margin (+x is the left, so the waypoint at x = 0 is to the right).
    CHECK(follower.update({6.0f, 8.0f}) == world::Command::Right);
    CHECK(follower.switches() == 2);
}
