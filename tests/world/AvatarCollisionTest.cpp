#include "world/AvatarCollision.h"

#include "WorldFixture.h"

#include <catch2/catch.hpp>

#include <random>

using feint::motion::Aabb;
using feint::motion::Placement;
using feint::world::Scene;

namespace {

nlohmann::json randomScene(std::mt19937& rng, int index) {
    nlohmann::json doc = feint::test::minimalSceneDocument();
    std::uniform_real_distribution<float> half_field(6.0f, 25.0f);
    const float h = half_field(rng);
    doc["bounds"] = {{"min", {-h, -h}}, {"max", {h, h}}};
    std::uniform_real_distribution<float> pos(-h, h);
    std::uniform_real_distribution<float> size(0.05f, 2.5f);
    std::uniform_real_distribution<float> height(0.0f, 1.5f);
    std::uniform_int_distribution<int> count(0, 40);
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
        const glm::vec3 lo{pos(rng), height(rng), pos(rng)};
        const Aabb b{lo, lo + glm::vec3(size(rng), size(rng), size(rng))};
        doc["objects"].push_back(feint::test::staticObject("box_" + std::to_string(i), b));
    }
    if (index % 2 == 0) {
        const float px = pos(rng) * 0.5f;
        const float pz = pos(rng) * 0.5f;
        nlohmann::json wings = nlohmann::json::array();
        for (int w = 0; w < 4; ++w) {
            const float l = 1.4f;
            nlohmann::json mn = w == 0   ? nlohmann::json{px, 0, pz - 0.03}
                                : w == 1 ? nlohmann::json{px - 0.03, 0, pz}
                                : w == 2 ? nlohmann::json{px - l, 0, pz - 0.03}
                                         : nlohmann::json{px - 0.03, 0, pz - l};
            nlohmann::json mx = w == 0   ? nlohmann::json{px + l, 2.2, pz + 0.03}
                                : w == 1 ? nlohmann::json{px + 0.03, 2.2, pz + l}
                                : w == 2 ? nlohmann::json{px, 2.2, pz + 0.03}
                                         : nlohmann::json{px + 0.03, 2.2, pz};
            wings.push_back({{"part", "wing_" + std::to_string(w)}, {"min", mn}, {"max", mx}});
        }
        doc["objects"].push_back({{"name", "door"},
                                  {"kind", "rotating"},
                                  {"pivot", {px, pz}},
                                  {"rate_deg_per_s", 20 + index % 50},
                                  {"boxes", wings}});
    }
    if (index % 3 == 0) {
        const glm::vec3 lo{pos(rng), 0.0f, pos(rng)};
        doc["objects"].push_back({{"name", "slider"},
                                  {"kind", "sliding"},
                                  {"offset", {3.0, 0.0, -2.0}},
                                  {"period_s", 5.0},
                                  {"boxes",
                                   {{{"part", "body"},
                                     {"min", {lo.x, lo.y, lo.z}},
                                     {"max", {lo.x + 1.0, lo.y + 1.2, lo.z + 1.0}}}}}});
    }
    return doc;
}

}  // namespace

TEST_CASE("firstCollidingFrame equals brute force over random scenes and queries (seeded)") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(424242u);
    int collided = 0;
    int clear = 0;
    for (int s = 0; s < 80; ++s) {
        const Scene scene = Scene::parse(randomScene(rng, s), "random scene " + std::to_string(s));
        const float h = scene.bounds().max.x;
        std::uniform_real_distribution<float> pos(-h, h);
        std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
        std::uniform_real_distribution<double> time(0.0, 60.0);
        for (int q = 0; q < 40; ++q) {
            const int clip = 1 + static_cast<int>(rng() % 22u);
            const int n = lib.clip(clip).frameCount();
            const int begin = static_cast<int>(rng() % static_cast<unsigned>(n));
            const int end =
                q % 4 == 0 ? n : begin + 1 + static_cast<int>(rng() % static_cast<unsigned>(n));
            const Placement p{{pos(rng), pos(rng)}, yaw(rng)};
            const double t0 = time(rng);
            const auto fast =
                feint::world::firstCollidingFrame(scene, vol, clip, p, t0, begin, end);
            const auto slow =
                feint::world::firstCollidingFrameBruteForce(scene, vol, clip, p, t0, begin, end);
            REQUIRE(fast == slow);
            (fast ? collided : clear) += 1;
        }
    }
    // Both answers were exercised often.
    CHECK(collided > 500);
    CHECK(clear > 500);
}

TEST_CASE("firstCollidingFrame: walking into a wall collides where the body reaches it") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    nlohmann::json doc = feint::test::minimalSceneDocument();
    // A wall 0.6 m ahead; the walk moves 0.045 m per frame; the foot reaches 0.17 m ahead of
    // the root, so contact comes about (0.6 - 0.17) / 0.045 = 9.6 frames in.
    doc["objects"].push_back(
        feint::test::staticObject("wall", {{-2.0f, 0.0f, 0.6f}, {2.0f, 2.0f, 0.8f}}));
    const Scene scene = Scene::parse(doc, "wall");
    const auto f = feint::world::firstCollidingFrame(scene, vol, 2, Placement{}, 0.0, 0,
                                                     lib.clip(2).frameCount());
    REQUIRE(f);
    CHECK(*f >= 8);
    CHECK(*f <= 11);
    // Facing away from the wall: clear.
    const Placement away{{0.0f, 0.0f}, 3.14159265f};
    CHECK_FALSE(feint::world::firstCollidingFrame(scene, vol, 2, away, 0.0, 0, 21));
    // Frames before the contact are clear when asked alone.
    CHECK_FALSE(feint::world::firstCollidingFrame(scene, vol, 2, Placement{}, 0.0, 0, *f));
}

TEST_CASE("firstCollidingFrame: the field's edge acts as a wall") {
    const auto& vol = feint::test::volumes();
    nlohmann::json doc = feint::test::minimalSceneDocument();
    doc["bounds"] = {{"min", {-5, -5}}, {"max", {5, 1.0}}};
    const Scene scene = Scene::parse(doc, "small field");
    CHECK(feint::world::firstCollidingFrame(scene, vol, 2, Placement{}, 0.0, 0, 21));
    CHECK_FALSE(feint::world::firstCollidingFrame(scene, vol, 13, Placement{}, 0.0, 0, 20));
}

TEST_CASE("firstCollidingFrame: a revolving door blocks at some times and not at others") {
    const auto& vol = feint::test::volumes();
    const Scene scene = feint::test::shippedScene("revolving_door");
    // Standing 1.0 m before the pivot (0, 6), within the wings' reach: the wings sweep through
    // the figure as they turn.
    const Placement p{{0.0f, 5.0f}, 0.0f};
    int blocked = 0;
    int free = 0;
    for (int k = 0; k < 24; ++k) {
        const double t = k * 0.125;  // 3 s: a quarter turn at 30 deg/s
        const bool hit = feint::world::firstCollidingFrame(scene, vol, 13, p, t, 0, 1).has_value();
        (hit ? blocked : free) += 1;
    }
    CHECK(blocked > 0);
    CHECK(free > 0);
}

TEST_CASE("firstCollidingFrame over gathered obstacles equals brute force (seeded)") {
    // As the planner asks: the successors of a clip share one start, one gather over the union
    // of their bounds serves them all.
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(515151u);
    int collided = 0;
    int clear = 0;
    feint::world::NearbyObstacles near;
    for (int s = 0; s < 60; ++s) {
        const Scene scene = Scene::parse(randomScene(rng, s), "random scene " + std::to_string(s));
        const float h = scene.bounds().max.x;
        std::uniform_real_distribution<float> pos(-h, h);
        std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
        std::uniform_real_distribution<double> time(0.0, 60.0);
        for (int q = 0; q < 20; ++q) {
            const Placement p{{pos(rng), pos(rng)}, yaw(rng)};
            const feint::motion::PlacementTransform start(p);
            const double t0 = time(rng);
            const int parent = 1 + static_cast<int>(rng() % 22u);
            Aabb region = Aabb::empty();
            for (int next : lib.clip(parent).next) {
                region.merge(vol.clipBound(next, start, 0, lib.clip(next).frameCount()));
            }
            near.gather(scene, region);
            for (int next : lib.clip(parent).next) {
                const int n = lib.clip(next).frameCount();
                const auto fast =
                    feint::world::firstCollidingFrame(scene, vol, near, next, start, t0, 0, n);
                const auto slow =
                    feint::world::firstCollidingFrameBruteForce(scene, vol, next, p, t0, 0, n);
                REQUIRE(fast == slow);
                (fast ? collided : clear) += 1;
            }
        }
    }
    CHECK(collided > 300);
    CHECK(clear > 300);
}
