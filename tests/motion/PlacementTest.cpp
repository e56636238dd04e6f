#include "motion/Placement.h"

#include <catch2/catch.hpp>

#include <cmath>

using feint::motion::Placement;
using feint::motion::wrapAngle;

namespace {
constexpr float kPi = 3.14159265358979f;
}

TEST_CASE("Placement: yaw 0 faces +Z and a positive yaw turns left") {
    Placement p;
    CHECK(p.forward().x == Approx(0.0f).margin(1e-6));
    CHECK(p.forward().y == Approx(1.0f));
    p.yaw = kPi / 2;
    // Facing +Z, the avatar's left is +X; a quarter turn left faces +X.
    CHECK(p.forward().x == Approx(1.0f));
    CHECK(p.forward().y == Approx(0.0f).margin(1e-6));
    CHECK(p.left().x == Approx(0.0f).margin(1e-6));
    CHECK(p.left().y == Approx(-1.0f));
}

TEST_CASE("Placement: compose and relativeOf are inverse") {
    const Placement a{{1.0f, 2.0f}, 0.7f};
    const Placement rel{{0.5f, -3.0f}, -2.0f};
    const Placement w = a.compose(rel);
    const Placement back = a.relativeOf(w);
    CHECK(back.position.x == Approx(rel.position.x).margin(1e-5));
    CHECK(back.position.y == Approx(rel.position.y).margin(1e-5));
    CHECK(back.yaw == Approx(rel.yaw).margin(1e-5));
    // Walking 1 m forward from a placement moves along its forward vector.
    const Placement step = a.compose({{0.0f, 1.0f}, 0.0f});
    CHECK(step.position.x - a.position.x == Approx(a.forward().x));
    CHECK(step.position.y - a.position.y == Approx(a.forward().y));
}

TEST_CASE("wrapAngle keeps angles between -pi (excluded) and pi") {
    CHECK(wrapAngle(3 * kPi) == Approx(kPi));
    CHECK(wrapAngle(-kPi) == Approx(kPi));
    CHECK(wrapAngle(0.25f) == Approx(0.25f));
    CHECK(wrapAngle(-7.0f) == Approx(-7.0f + 2 * kPi));
}
