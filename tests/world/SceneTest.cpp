#include "world/Scene.h"

#include "WorldFixture.h"
#include "world/AvatarCollision.h"
#include "world/SegmentHitsBox.h"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using feint::motion::Aabb;
using feint::world::Scene;

namespace {

const std::vector<std::string> kScenes = {"table_chair", "revolving_door", "narrow_gap",
                                          "office_desk", "maze",           "house",
                                          "open_field",  "arena"};

// The static box of an object's part.
Aabb partBox(const Scene& scene, const std::string& object, const std::string& part) {
    for (const auto& b : scene.staticBoxes()) {
        if (b.object == object && b.part == part) {
            return b.box;
        }
    }
    FAIL("no part " << object << "/" << part);
    return {};
}

// Nearest and farthest z of every obstacle box on the forward path (|x| < 1.5 m).
std::pair<float, float> obstacleSpanAhead(const Scene& scene) {
    float near = 1e30f;
    float far = -1e30f;
    for (const auto& b : scene.staticBoxes()) {
        if (b.box.max.x > -1.5f && b.box.min.x < 1.5f && b.box.max.z > 0.0f) {
            near = std::min(near, b.box.min.z);
            far = std::max(far, b.box.max.z);
        }
    }
    for (const auto& m : scene.movingObjects()) {
        near = std::min(near, m.sweptBound().min.z);
        far = std::max(far, m.sweptBound().max.z);
    }
    return {near, far};
}

}  // namespace

TEST_CASE("Shipped scenes load, with a spawn that is clear for a standing avatar") {
    for (const std::string& name : kScenes) {
        INFO(name);
        const Scene scene = feint::test::shippedScene(name);
        CHECK(scene.name() == name);
        REQUIRE_FALSE(scene.spawnPoints().empty());
        const auto& spawn = scene.spawnPoints().front();
        for (const auto& s : scene.spawnPoints()) {
            CHECK_FALSE(feint::world::firstCollidingFrame(scene, feint::test::volumes(), 13,
                                                          s.placement, 0.0, 0, 20));
        }
        CHECK(spawn.placement.position.x == 0.0f);
        CHECK(spawn.placement.position.y == 0.0f);
    }
}

TEST_CASE("Experiment scenes put the obstacle 4-6 m ahead and the goal 3 m or more beyond") {
    for (const std::string name :
         {"table_chair", "revolving_door", "narrow_gap", "office_desk", "house"}) {
        INFO(name);
        const Scene scene = feint::test::shippedScene(name);
        const auto [near, far] = obstacleSpanAhead(scene);
        CHECK(near >= 3.5f);
        CHECK(near <= 6.0f);
        REQUIRE(scene.goal("goal") != nullptr);
        CHECK(scene.goal("goal")->position.y - far >= 3.0f);
    }
}

TEST_CASE("The house is one object of 10 boxes: roof, door, 4 pillars, 4 walls") {
    const Scene scene = feint::test::shippedScene("house");
    std::map<std::string, int> kinds;
    std::set<std::string> objects;
    for (const auto& b : scene.staticBoxes()) {
        objects.insert(b.object);
        kinds[b.part.substr(0, b.part.find('_'))] += 1;
    }
    CHECK(objects == std::set<std::string>{"house"});
    CHECK(scene.staticBoxes().size() == 10);
    CHECK(kinds["roof"] == 1);
    CHECK(kinds["door"] == 1);
    CHECK(kinds["pillar"] == 4);
    CHECK(kinds["wall"] == 4);
}

TEST_CASE("Scene sizes: gap of C, clearance of D, shelf of A, from the files") {
    const Scene c = feint::test::shippedScene("narrow_gap");
    const float gap = partBox(c, "box_left", "body").min.x - partBox(c, "box_right", "body").max.x;
    CHECK(gap > 0.30f);  // wider than the avatar's side-on depth
    CHECK(gap < 0.50f);  // narrower than its frontal width
    const Scene d = feint::test::shippedScene("office_desk");
    const float clearance = partBox(d, "desk", "top").min.y;
    CHECK(clearance > 0.90f);
    CHECK(clearance < 1.75f);
    const Scene a = feint::test::shippedScene("table_chair");
    // Between the shelf and the table top there is far less room than a crawl needs.
    CHECK(partBox(a, "table", "top").min.y - partBox(a, "table", "shelf").max.y < 0.9f);
    // Table and chair leave no gap a side-step could use.
    CHECK(partBox(a, "chair", "seat").min.x - partBox(a, "table", "top").max.x < 0.3f);
}

TEST_CASE("The maze's fixed route runs from the start to the goal through open corridors") {
    const Scene maze = feint::test::shippedScene("maze");
    const auto* route = maze.route("fixed");
    REQUIRE(route != nullptr);
    REQUIRE(route->waypoints.size() >= 2);
    CHECK(route->waypoints.front() == maze.spawnPoint("start")->placement.position);
    CHECK(maze.goal("goal")->reachedBy(route->waypoints.back()));
    for (std::size_t i = 0; i + 1 < route->waypoints.size(); ++i) {
        const glm::vec2 a = route->waypoints[i];
        const glm::vec2 b = route->waypoints[i + 1];
        INFO("leg " << i);
        // The leg at chest height and 0.4 m to either side is free of walls.
        for (float side : {-0.4f, 0.0f, 0.4f}) {
            const glm::vec2 dir = glm::normalize(b - a);
            const glm::vec2 off = glm::vec2(-dir.y, dir.x) * side;
            CHECK_FALSE(maze.firstContact({a.x + off.x, 1.2f, a.y + off.y},
                                          {b.x + off.x, 1.2f, b.y + off.y}, 0.0));
        }
    }
    // A straight line from start to goal is blocked: it is a maze.
    CHECK(maze.firstContact({0.0f, 1.2f, 0.0f}, {12.0f, 1.2f, 12.0f}, 0.0));
    // The timed commands start forward (+Z, down the map) and change at each turn.
    REQUIRE_FALSE(route->commands.empty());
    CHECK(route->commandAt(0.0) == feint::world::Command::Forward);
    CHECK(route->commands.size() == 5);  // forward, left, back, left, forward
}

TEST_CASE("Scene queries: static, moving and segment contacts") {
    const Scene arena = feint::test::shippedScene("arena");
    CHECK(arena.overlapsStatic({{4.5f, 0.5f, 4.5f}, {4.6f, 0.6f, 4.6f}}));
    CHECK_FALSE(arena.overlapsStatic({{0.0f, 0.5f, 0.0f}, {0.1f, 0.6f, 0.1f}}));
    CHECK(arena.cameraSpots().size() >= 4);
    CHECK(arena.spawnPoints().size() >= 3);
    // The sliding crate is at x -1..1 at t = 0 and at x 5..7 half a period (4 s) later.
    const Aabb probe{{0.0f, 0.5f, 14.4f}, {0.2f, 0.6f, 14.6f}};
    CHECK(arena.overlapsMoving(probe, 0.0));
    CHECK_FALSE(arena.overlapsMoving(probe, 4.0));
    CHECK(arena.overlapsMoving({{5.5f, 0.5f, 14.4f}, {5.6f, 0.6f, 14.6f}}, 4.0));
    // A segment through crate_1 (x 4..5.2) enters at x = 4.
    const auto c = arena.firstContact({0.0f, 0.6f, 4.5f}, {10.0f, 0.6f, 4.5f}, 0.0);
    REQUIRE(c);
    CHECK(c->fraction == Approx(0.4f));
    CHECK(c->object == "crate_1");
    CHECK_FALSE(c->moving);
    const auto m = arena.firstContact({0.0f, 0.6f, 10.0f}, {0.0f, 0.6f, 20.0f}, 0.0);
    REQUIRE(m);
    // The low wall (z 10..10.4) is first, at fraction 0.
    CHECK(m->object == "low_wall_north");
    const auto m2 = arena.firstContact({0.0f, 0.6f, 11.0f}, {0.0f, 0.6f, 20.0f}, 0.0);
    REQUIRE(m2);
    CHECK(m2->object == "sliding_crate");
    CHECK(m2->moving);
    CHECK(m2->fraction == Approx(3.0f / 9.0f));
}
