#include "protocol/PoseCodec.h"

#include <catch2/catch.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <random>

using namespace feint::protocol;

namespace {

PoseSnapshot randomSnapshot(std::mt19937& rng, std::size_t avatars) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    PoseSnapshot snapshot;
    snapshot.time_ms = 123456;
    snapshot.bounds_min_m = {-50.0f, -1.0f, -50.0f};
    snapshot.bounds_max_m = {50.0f, 4.0f, 50.0f};
    for (std::size_t i = 0; i < avatars; ++i) {
        AvatarPose pose;
        pose.avatar = static_cast<AvatarId>(i);
        pose.root_m = {50.0f * unit(rng), 1.5f + 2.5f * unit(rng), 50.0f * unit(rng)};
        for (glm::quat& r : pose.rotations) {
            r = glm::normalize(glm::quat(unit(rng), unit(rng), unit(rng), unit(rng)));
        }
        snapshot.avatars.push_back(pose);
    }
    return snapshot;
}

}  // namespace

TEST_CASE("a pose frame is 34 bytes plus 72 per avatar", "[protocol]") {
    std::mt19937 rng(1u);
    for (const std::size_t count : {0u, 1u, 20u}) {
        CHECK(encodePoseSnapshot(randomSnapshot(rng, count)).size() == 34 + 72 * count);
    }
}

TEST_CASE("pose frames keep root positions within half a step and rotations within 0.25 deg",
          "[protocol]") {
    std::mt19937 rng(2u);
    const PoseSnapshot sent = randomSnapshot(rng, 200);
    const auto result = decodePoseSnapshot(encodePoseSnapshot(sent));
    REQUIRE(std::get_if<PoseSnapshot>(&result) != nullptr);
    const PoseSnapshot& got = std::get<PoseSnapshot>(result);
    REQUIRE(got.avatars.size() == sent.avatars.size());
    CHECK(got.time_ms == sent.time_ms);
    float worst_angle = 0.0f;
    for (std::size_t i = 0; i < sent.avatars.size(); ++i) {
        CHECK(got.avatars[i].avatar == sent.avatars[i].avatar);
        for (int axis = 0; axis < 3; ++axis) {
            const float step = (sent.bounds_max_m[axis] - sent.bounds_min_m[axis]) / 65535.0f;
            CHECK(std::fabs(got.avatars[i].root_m[axis] - sent.avatars[i].root_m[axis]) <=
                  0.5f * step + 1e-5f);
        }
        for (std::size_t p = 0; p < kPartCount; ++p) {
            const float dot =
                std::fabs(glm::dot(got.avatars[i].rotations[p], sent.avatars[i].rotations[p]));
            worst_angle = std::max(worst_angle, 2.0f * std::acos(std::min(1.0f, dot)));
        }
    }
    CHECK(worst_angle < 0.25f * 3.14159265f / 180.0f);
}

TEST_CASE("a root outside the bounds is clamped to them", "[protocol]") {
    PoseSnapshot sent;
    sent.avatars.resize(1);
    sent.avatars[0].root_m = {1000.0f, -1000.0f, 0.0f};
    const auto result = decodePoseSnapshot(encodePoseSnapshot(sent));
    REQUIRE(std::get_if<PoseSnapshot>(&result) != nullptr);
    const glm::vec3 root = std::get<PoseSnapshot>(result).avatars[0].root_m;
    CHECK(root.x == Approx(50.0f));
    CHECK(root.y == Approx(-50.0f));
}

TEST_CASE("the identity and a zero quaternion pack to the exact identity", "[protocol]") {
    glm::quat q;
    REQUIRE(unpackRotation(packRotation(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)), q));
    CHECK(q.w == 1.0f);
    CHECK(q.x == 0.0f);
    REQUIRE(unpackRotation(packRotation(glm::quat(0.0f, 0.0f, 0.0f, 0.0f)), q));
    CHECK(q.w == 1.0f);
    // q and -q are the same rotation: both pack alike.
    const glm::quat r = glm::normalize(glm::quat(0.3f, -0.5f, 0.7f, 0.1f));
    CHECK(packRotation(r) == packRotation(-r));
}
