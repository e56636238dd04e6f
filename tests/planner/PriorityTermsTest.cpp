#include "planner/PriorityTerms.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace feint::planner;

TEST_CASE("positionMatch (7.1-7.2): the way made along the command, in metres, never below 0") {
    const glm::vec2 u{0.0f, 1.0f};
    const glm::vec2 origin{1.0f, 1.0f};
    CHECK(positionMatch(u, origin, {1.0f, 3.0f}) == Approx(2.0f));   // 2 m ahead
    CHECK(positionMatch(u, origin, {1.0f, 1.5f}) == Approx(0.5f));   // 0.5 m ahead
    CHECK(positionMatch(u, origin, {3.0f, 1.0f}) == Approx(0.0f));   // beside
    CHECK(positionMatch(u, origin, {1.0f, -2.0f}) == Approx(0.0f));  // behind: 0, not -3
    CHECK(positionMatch(u, origin, {1.0f, 1.0f}) == Approx(0.0f));   // on the spot
    // 45 degrees off, 2 m away: 2 cos 45 = 1.414214 m of way.
    CHECK(positionMatch(u, origin, {1.0f + std::sqrt(2.0f), 1.0f + std::sqrt(2.0f)}) ==
          Approx(1.414214f));
}

TEST_CASE("agingFactor (7.5): 1 - mu (t_node - t_avatar), floored at 0") {
    CHECK(agingFactor(0.25f, 3.0, 1.0) == Approx(0.5f));
    CHECK(agingFactor(0.25f, 1.0, 1.0) == Approx(1.0f));
    CHECK(agingFactor(0.25f, 10.0, 1.0) == Approx(0.0f));
}

TEST_CASE("depthFactor (7.12): 1 + mu (t_node - t_avatar)") {
    CHECK(depthFactor(0.5f, 3.0, 1.0) == Approx(2.0f));
    CHECK(depthFactor(0.0f, 3.0, 1.0) == Approx(1.0f));
}

TEST_CASE("bloodFactor (7.13): 1 - mu (B_avatar - B_node), floored at 0") {
    CHECK(bloodFactor(0.02f, 100.0f, 80.0f) == Approx(0.6f));
    CHECK(bloodFactor(0.02f, 100.0f, 100.0f) == Approx(1.0f));
    CHECK(bloodFactor(0.02f, 100.0f, 0.0f) == Approx(0.0f));
}

TEST_CASE("rocketAvoidRate (Figure 6.18): distance to the segment over D_max") {
    const glm::vec3 start{0.0f, 1.0f, 0.0f};
    const glm::vec3 end{10.0f, 1.0f, 0.0f};
    // 1 m beside the middle of the path, D_max 2: 0.5.
    CHECK(rocketAvoidRate(start, end, {5.0f, 1.0f, 1.0f}, 2.0f) == Approx(0.5f));
    // Far away: 1.
    CHECK(rocketAvoidRate(start, end, {5.0f, 1.0f, 3.0f}, 2.0f) == Approx(1.0f));
    // On the path: 0.
    CHECK(rocketAvoidRate(start, end, {5.0f, 1.0f, 0.0f}, 2.0f) == Approx(0.0f));
    // Beyond the end: b is clamped, so the distance is to the end point (sqrt(1 + 1) / 2).
    CHECK(rocketAvoidRate(start, end, {11.0f, 1.0f, 1.0f}, 2.0f) == Approx(std::sqrt(2.0f) / 2));
    // Unclamped, this point would be at distance 1 from the line: the clamp matters.
    CHECK(rocketAvoidRate(start, end, {13.0f, 1.0f, 1.0f}, 2.0f) == Approx(1.0f));
}

TEST_CASE("userAvoidRate (Figure 6.19): distance times angle to the view over D_max") {
    const glm::vec3 camera{0.0f, 1.0f, 0.0f};
    const glm::vec3 view{0.0f, 0.0f, 1.0f};
    // Straight ahead: angle 0, rate 0 (the most dangerous place).
    CHECK(userAvoidRate(camera, view, {0.0f, 1.0f, 10.0f}, 2.0f) == Approx(0.0f));
    // 10 m away, 0.1 rad off the view: d = 1, rate 0.5.
    const float a = 0.1f;
    CHECK(userAvoidRate(camera, view, {10.0f * std::sin(a), 1.0f, 10.0f * std::cos(a)}, 2.0f) ==
          Approx(0.5f).epsilon(1e-3));
    // Behind the camera: angle pi, far from the line of sight.
    CHECK(userAvoidRate(camera, view, {0.0f, 1.0f, -5.0f}, 2.0f) == Approx(1.0f));
}
