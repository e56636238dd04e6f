#include "world/Rocket.h"

#include "WorldFixture.h"
#include "world/World.h"

#include <catch2/catch.hpp>

using feint::motion::BodyPart;
using feint::motion::Placement;
using feint::world::Scene;
using feint::world::World;
using feint::world::WorldEvent;
using feint::world::WorldEventKind;

namespace {

std::vector<WorldEvent> ofKind(const std::vector<WorldEvent>& events, WorldEventKind kind) {
    std::vector<WorldEvent> out;
    for (const WorldEvent& e : events) {
        if (e.kind == kind) {
            out.push_back(e);
        }
    }
    return out;
}

}  // namespace

TEST_CASE("Rocket: constant velocity from its launch") {
    feint::world::Rocket r;
    r.origin = {1.0f, 2.0f, 3.0f};
    r.velocity = {10.0f, 0.0f, -5.0f};
    r.launch_time_s = 2.0;
    r.lifetime_s = 3.0;
    CHECK(r.positionAt(2.0).x == Approx(1.0f));
    CHECK(r.positionAt(2.5).x == Approx(6.0f));
    CHECK(r.positionAt(2.5).z == Approx(0.5f));
    CHECK(r.expiryTime() == Approx(5.0));
}

TEST_CASE("Rocket: a 40 m/s rocket does not tunnel through a 5 cm hand box") {
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, feint::test::library(), feint::test::volumes());
    const auto avatar = world.spawnAvatar(Placement{}, 13);
    REQUIRE(avatar);
    // Steps of one frame (1/30 s): the rocket moves 1.33 m per step, 27 times the hand's
    // 5 cm width, and arrives in the middle of step 7, when frame 7 plays.
    const double dt = 1.0 / 30.0;
    const double arrival = 7.5 * dt;
    const glm::vec3 hand = *world.partCenterAt(*avatar, BodyPart::HandLeft, arrival);
    const float speed = 40.0f;
    const glm::vec3 origin = hand + glm::vec3(speed * static_cast<float>(arrival), 0.0f, 0.0f);
    // Its positions at the step boundaries straddle the hand without touching it.
    const float before = origin.x - speed * 7.0f * static_cast<float>(dt);
    const float after = origin.x - speed * 8.0f * static_cast<float>(dt);
    CHECK(before - hand.x > 0.5f);
    CHECK(hand.x - after > 0.5f);
    REQUIRE(world.launchRocket(origin, {-speed, 0.0f, 0.0f}, 2.0, 1));
    for (int i = 0; i < 20; ++i) {
        world.step(dt);
    }
    const auto events = world.drainEvents();
    const auto hits = ofKind(events, WorldEventKind::RocketHit);
    REQUIRE(hits.size() == 1);
    CHECK(hits[0].part == BodyPart::HandLeft);
    CHECK(hits[0].time_s > 7.0 * dt);
    CHECK(hits[0].time_s < 8.0 * dt);
    CHECK(hits[0].position.x == Approx(hand.x + 0.025f).margin(0.02));
    CHECK(world.avatar(*avatar)->health == Approx(90.0));
}

TEST_CASE("Rocket: explodes at the first contact in time, not the first box listed") {
    nlohmann::json doc = feint::test::minimalSceneDocument();
    // Listed far first, near second; the rocket flies +Z through both.
    doc["objects"].push_back(
        feint::test::staticObject("far", {{-1.0f, 0.0f, 20.0f}, {1.0f, 2.0f, 21.0f}}));
    doc["objects"].push_back(
        feint::test::staticObject("near", {{-1.0f, 0.0f, 10.0f}, {1.0f, 2.0f, 10.2f}}));
    const Scene scene = Scene::parse(doc, "two walls");
    World world(scene, feint::test::library(), feint::test::volumes());
    // One big step covers both walls.
    REQUIRE(world.launchRocket({0.0f, 1.0f, 5.0f}, {0.0f, 0.0f, 50.0f}, 5.0, 0));
    world.step(0.5);
    const auto exploded = ofKind(world.drainEvents(), WorldEventKind::RocketExploded);
    REQUIRE(exploded.size() == 1);
    CHECK(exploded[0].object == "near");
    CHECK(exploded[0].object_part == "body");
    CHECK(exploded[0].time_s == Approx(0.1));
    CHECK(exploded[0].position.z == Approx(10.0f));
    CHECK(world.rockets().empty());
}

TEST_CASE("Rocket: an avatar behind an obstacle is shielded, a rocket that misses expires") {
    nlohmann::json doc = feint::test::minimalSceneDocument();
    doc["objects"].push_back(
        feint::test::staticObject("shield", {{-1.0f, 0.0f, 2.0f}, {1.0f, 2.0f, 2.2f}}));
    const Scene scene = Scene::parse(doc, "shield");
    World world(scene, feint::test::library(), feint::test::volumes());
    const auto avatar = world.spawnAvatar(Placement{}, 13);
    REQUIRE(avatar);
    // From +Z towards the avatar's chest: the shield is in the way.
    REQUIRE(world.launchRocket({0.0f, 1.4f, 10.0f}, {0.0f, 0.0f, -25.0f}, 2.0, 0));
    // Passing high over everything.
    REQUIRE(world.launchRocket({0.0f, 5.0f, 10.0f}, {0.0f, 0.0f, -25.0f}, 1.0, 0));
    for (int i = 0; i < 120; ++i) {
        world.step(1.0 / 60.0);
    }
    const auto events = world.drainEvents();
    CHECK(ofKind(events, WorldEventKind::RocketExploded).size() == 1);
    const auto expired = ofKind(events, WorldEventKind::RocketExpired);
    REQUIRE(expired.size() == 1);
    CHECK(expired[0].time_s == Approx(1.0));
    CHECK(expired[0].position.z == Approx(-15.0f));
    CHECK(ofKind(events, WorldEventKind::RocketHit).empty());
    CHECK(world.avatar(*avatar)->health == Approx(100.0));
}

TEST_CASE("Rocket: a moving obstacle is met where it is at that time") {
    const Scene arena = feint::test::shippedScene("arena");
    // The sliding crate spans x -1..1 at t = 0 and x 5..7 at t = 4 s (z 14..15).
    for (double launch : {0.0, 4.0}) {
        World world(arena, feint::test::library(), feint::test::volumes());
        while (world.time() < launch - 1e-9) {
            world.step(0.5);
        }
        REQUIRE(world.launchRocket({0.0f, 0.6f, 12.0f}, {0.0f, 0.0f, 30.0f}, 0.5, 0));
        for (int i = 0; i < 40; ++i) {
            world.step(1.0 / 60.0);
        }
        const auto events = world.drainEvents();
        if (launch == 0.0) {
            REQUIRE(ofKind(events, WorldEventKind::RocketExploded).size() == 1);
            CHECK(ofKind(events, WorldEventKind::RocketExploded)[0].object == "sliding_crate");
        } else {
            CHECK(ofKind(events, WorldEventKind::RocketExploded).empty());
            CHECK(ofKind(events, WorldEventKind::RocketExpired).size() == 1);
        }
    }
}
