#include "sim/CommandDirection.h"

#include <catch2/catch.hpp>

#include <cmath>

using feint::sim::commandDirection;
using feint::world::Command;

namespace {

bool near(const glm::vec2& a, const glm::vec2& b) {
    return std::abs(a.x - b.x) < 1e-6f && std::abs(a.y - b.y) < 1e-6f;
}

}  // namespace

TEST_CASE("commandDirection: the four commands around a forward direction", "[sim]") {
    // The scene's default forward, +Z: left is +X (world::Command).
    const glm::vec2 z{0.0f, 1.0f};
    CHECK(near(commandDirection(Command::Forward, z), {0.0f, 1.0f}));
    CHECK(near(commandDirection(Command::Back, z), {0.0f, -1.0f}));
    CHECK(near(commandDirection(Command::Left, z), {1.0f, 0.0f}));
    CHECK(near(commandDirection(Command::Right, z), {-1.0f, 0.0f}));
    // A pilot looking along +X (view yaw pi/2): left is -Z.
    const glm::vec2 x{1.0f, 0.0f};
    CHECK(near(commandDirection(Command::Left, x), {0.0f, -1.0f}));
    CHECK(near(commandDirection(Command::Right, x), {0.0f, 1.0f}));
}
