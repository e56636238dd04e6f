#include "world/World.h"

#include "WorldFixture.h"
#include "world/RocketLauncher.h"

#include <catch2/catch.hpp>

#include <map>
#include <random>

using feint::motion::Placement;
using feint::world::AppendResult;
using feint::world::AvatarHandle;
using feint::world::RocketLauncher;
using feint::world::RocketLauncherSettings;
using feint::world::Scene;
using feint::world::World;
using feint::world::WorldEvent;
using feint::world::WorldEventKind;

namespace {

// A scripted chooser: the walk loop 1 -> 2 -> 3 -> 2 -> 3 ..., or stand forever.
int nextClip(int current, bool walk) {
    if (!walk) {
        return 13;
    }
    return current == 2 ? 3 : 2;
}

void feed(World& world, const std::map<std::uint32_t, bool>& walking, double horizon_s) {
    for (const AvatarHandle h : world.avatarsNeedingSegment(horizon_s)) {
        const int current = world.avatar(h)->segments.back().clip;
        REQUIRE(world.appendSegment(h, nextClip(current, walking.at(h.index))) ==
                AppendResult::Appended);
    }
}

// The golden scenario: the arena, a walker and a stander, a random launcher at each and
// random pitch; n steps of 1/60 s.
std::uint64_t runScenario(std::uint32_t seed, int steps, std::vector<std::uint64_t>* trace,
                          const feint::world::WorldSettings& settings = {}) {
    static const Scene arena = feint::test::shippedScene("arena");
    World world(arena, feint::test::library(), feint::test::volumes(), settings);
    const AvatarHandle walker = *world.spawnAvatar(arena.spawnPoint("center")->placement, 1);
    const AvatarHandle stander = *world.spawnAvatar(arena.spawnPoint("east")->placement, 13);
    const std::map<std::uint32_t, bool> walking = {{walker.index, true}, {stander.index, false}};
    RocketLauncherSettings a;
    a.seed = seed;
    a.pitch_deg.reset();
    a.shooter = 1;
    a.max_alive = 5;
    a.lead = true;
    RocketLauncherSettings b = a;
    b.seed = seed + 1;
    b.shooter = 2;
    b.speed_mps = 35.0;
    RocketLauncher la(a);
    RocketLauncher lb(b);
    for (int i = 0; i < steps; ++i) {
        feed(world, walking, 1.0 / 60.0);
        la.update(world, walker);
        lb.update(world, stander);
        world.step(1.0 / 60.0);
        world.drainEvents();
        if (trace != nullptr) {
            trace->push_back(world.hash());
        }
    }
    return world.hash();
}

}  // namespace

TEST_CASE("World: handles of removed avatars and ended rockets are stale") {
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, feint::test::library(), feint::test::volumes());
    const auto a = world.spawnAvatar(Placement{}, 13);
    REQUIRE(a);
    CHECK(world.avatar(*a) != nullptr);
    CHECK(world.removeAvatar(*a));
    CHECK(world.avatar(*a) == nullptr);
    CHECK_FALSE(world.removeAvatar(*a));
    CHECK(world.appendSegment(*a, 13) == AppendResult::StaleHandle);
    // The slot is reused with a new generation; the old handle stays stale.
    const auto b = world.spawnAvatar(Placement{}, 13);
    REQUIRE(b);
    CHECK(b->index == a->index);
    CHECK(b->generation != a->generation);
    CHECK(world.avatar(*a) == nullptr);
    CHECK(world.avatar(*b) != nullptr);
    const auto r = world.launchRocket({0.0f, 1.0f, 100.0f}, {0.0f, 0.0f, 1.0f}, 0.5, 0);
    REQUIRE(r);
    CHECK(world.rocket(*r) != nullptr);
    world.step(1.0);
    CHECK(world.rocket(*r) == nullptr);
    // Capacity is fixed: a full world reports it.
    feint::world::WorldSettings small;
    small.max_avatars = 1;
    World tiny(scene, feint::test::library(), feint::test::volumes(), small);
    CHECK(tiny.spawnAvatar(Placement{}, 13));
    CHECK_FALSE(tiny.spawnAvatar(Placement{}, 13));
    CHECK_FALSE(tiny.spawnAvatar(Placement{}, 99));
    // Bad rockets are refused.
    CHECK_FALSE(world.launchRocket({0.0f, 1.0f, 0.0f}, {std::nanf(""), 0.0f, 0.0f}, 1.0, 0));
    CHECK_FALSE(world.launchRocket({0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 0.0, 0));
}

TEST_CASE("World: segments follow at the blend window, placed at the successor placement") {
    const auto& lib = feint::test::library();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, feint::test::volumes());
    const Placement start{{1.0f, 2.0f}, 0.5f};
    const AvatarHandle a = *world.spawnAvatar(start, 1);
    CHECK(world.avatarsNeedingSegment().empty());
    CHECK(*world.nextSegmentTime(a) == Approx(lib.advanceSeconds(1)));
    CHECK(world.appendSegment(a, 13) == AppendResult::NotASuccessor);
    CHECK(world.appendSegment(a, 2) == AppendResult::Appended);
    const auto& s = world.avatar(a)->segments;
    REQUIRE(s.size() == 2);
    CHECK(s[1].start_time_s == Approx(lib.advanceSeconds(1)));
    const Placement expected = start.compose(lib.successorPlacement(1));
    CHECK(s[1].placement.position.x == Approx(expected.position.x));
    CHECK(s[1].placement.position.y == Approx(expected.position.y));
    CHECK(s[1].placement.yaw == Approx(expected.yaw));
    // The first stays while its successor blends in (n frames), then it is dropped.
    // (Its start is copied: once the first is dropped, s[1] is past the queue's end.)
    const double blend_s = lib.blendFrames() / static_cast<double>(lib.fps());
    const double second_start_s = s[1].start_time_s;
    while (world.time() < second_start_s + 0.01) {
        world.step(1.0 / 60.0);
    }
    CHECK(world.avatar(a)->segments.size() == 2);
    while (world.time() < second_start_s + blend_s + 0.01) {
        world.step(1.0 / 60.0);
    }
    CHECK(world.avatar(a)->segments.size() == 1);
    CHECK(world.avatar(a)->segments_committed == 2);
    // Clip 2 needs its successor within its own advance time.
    CHECK(world.avatarsNeedingSegment().empty());
    CHECK(world.avatarsNeedingSegment(lib.advanceSeconds(2)).size() == 1);
}

TEST_CASE("World: the committed motion is sampled unblended and extrapolated past the queue") {
    const auto& lib = feint::test::library();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 2);
    const auto s0 = world.sampleMotion(a, 0.1);
    REQUIRE(s0);
    CHECK(s0->segment.clip == 2);
    CHECK(s0->frame == 3);
    CHECK_FALSE(s0->extrapolated);
    // Past the queue: clip 2 again, placed at its successor placement.
    const double t = lib.advanceSeconds(2) + 0.1;
    const auto s1 = world.sampleMotion(a, t);
    REQUIRE(s1);
    CHECK(s1->extrapolated);
    CHECK(s1->frame == 3);
    CHECK(s1->segment.placement.position.y == Approx(lib.successorPlacement(2).position.y));
    // The chest moves forward with the walk.
    CHECK(world.partCenterAt(a, feint::motion::BodyPart::Chest, t)->z >
          world.partCenterAt(a, feint::motion::BodyPart::Chest, 0.1)->z + 0.5f);
}

TEST_CASE("World: a restart cuts the queue at now, a respawn starts the avatar over") {
    const auto& lib = feint::test::library();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 1);
    REQUIRE(world.appendSegment(a, 2) == AppendResult::Appended);
    REQUIRE(world.appendSegment(a, 3) == AppendResult::Appended);
    for (int i = 0; i < 30; ++i) {
        world.step(1.0 / 60.0);
    }
    world.drainEvents();
    const Placement here{{0.5f, 0.25f}, 1.0f};
    CHECK_FALSE(world.restartMotion(a, here, 999));
    REQUIRE(world.restartMotion(a, here, 13));
    // Clip 1 plays on until now, then 13 from now; 2 and 3 (queued later) are gone.
    const auto& q = world.avatar(a)->segments;
    REQUIRE(q.size() == 2);
    CHECK(q[0].clip == 1);
    CHECK(q[1].clip == 13);
    CHECK(q[1].start_time_s == Approx(world.time()));
    CHECK(q[1].placement.position.x == 0.5f);
    std::vector<WorldEvent> events = world.drainEvents();
    REQUIRE(events.size() == 1);
    CHECK(events[0].kind == WorldEventKind::MotionRestarted);
    CHECK(events[0].clip == 13);
    CHECK(events[0].time_s == Approx(world.time()));
    // A respawn: nothing before it, the health of a new avatar.
    world.launchRocket({0.5f, 1.2f, -3.0f}, {0.0f, 0.0f, 30.0f}, 1.0, 1);
    for (int i = 0; i < 30 && world.avatar(a)->hits_taken == 0; ++i) {
        world.step(1.0 / 60.0);
    }
    REQUIRE(world.avatar(a)->health < world.settings().initial_health);
    const Placement there{{-4.0f, 2.0f}, 0.0f};
    REQUIRE(world.respawnAvatar(a, there, 1));
    REQUIRE(world.avatar(a)->segments.size() == 1);
    CHECK(world.avatar(a)->segments[0].clip == 1);
    CHECK(world.avatar(a)->segments[0].placement.position.x == -4.0f);
    CHECK(world.avatar(a)->health == world.settings().initial_health);
    events = world.drainEvents();
    REQUIRE_FALSE(events.empty());
    CHECK(events.back().kind == WorldEventKind::MotionRestarted);
    CHECK_FALSE(world.respawnAvatar(AvatarHandle{}, there, 1));
}

TEST_CASE("World: every launched rocket ends in exactly one of hit, obstacle, expired") {
    const Scene arena = feint::test::shippedScene("arena");
    World world(arena, feint::test::library(), feint::test::volumes());
    const AvatarHandle walker = *world.spawnAvatar(arena.spawnPoint("center")->placement, 1);
    const AvatarHandle stander = *world.spawnAvatar(arena.spawnPoint("west")->placement, 13);
    const std::map<std::uint32_t, bool> walking = {{walker.index, true}, {stander.index, false}};
    RocketLauncherSettings settings;
    settings.seed = 99;
    settings.pitch_deg.reset();
    settings.max_alive = 10;
    RocketLauncher launcher(settings);
    std::mt19937 rng(5u);
    std::uniform_real_distribution<float> pos(-25.0f, 25.0f);
    std::uniform_real_distribution<float> vel(-30.0f, 30.0f);
    std::map<std::uint32_t, int> launched;
    std::map<std::uint32_t, int> ended;
    std::map<WorldEventKind, int> kinds;
    double health_lost = 0.0;
    for (int i = 0; i < 3000; ++i) {
        feed(world, walking, 1.0 / 60.0);
        if (i < 2400) {
            launcher.update(world, i % 240 < 120 ? walker : stander);
            if (i % 7 == 0) {
                // Wild shots from anywhere in any direction.
                world.launchRocket({pos(rng), 1.0f + std::fabs(pos(rng)) * 0.1f, pos(rng)},
                                   {vel(rng), vel(rng) * 0.1f, vel(rng)}, 1.5, 7);
            }
        }
        world.step(1.0 / 60.0);
        // The per-shooter counts follow every launch and every ending.
        std::map<int, int> alive;
        for (const auto h : world.rockets()) {
            alive[world.rocket(h)->shooter] += 1;
        }
        REQUIRE(world.rocketsAlive(7) == alive[7]);
        REQUIRE(world.rocketsAlive(settings.shooter) == alive[settings.shooter]);
        REQUIRE(world.rocketsAlive(12345) == 0);
        for (const WorldEvent& e : world.drainEvents()) {
            if (e.kind == WorldEventKind::SegmentAppended) {
                continue;
            }
            kinds[e.kind] += 1;
            if (e.kind == WorldEventKind::RocketLaunched) {
                launched[e.rocket_id] += 1;
            } else {
                ended[e.rocket_id] += 1;
                health_lost += e.damage;
            }
        }
    }
    CHECK(world.rockets().empty());
    CHECK(launched.size() > 300);
    CHECK(ended.size() == launched.size());
    for (const auto& [id, n] : launched) {
        INFO("rocket " << id);
        CHECK(n == 1);
        CHECK(ended[id] == 1);
    }
    // All three endings happened.
    CHECK(kinds[WorldEventKind::RocketHit] > 0);
    CHECK(kinds[WorldEventKind::RocketExploded] > 0);
    CHECK(kinds[WorldEventKind::RocketExpired] > 0);
    CHECK(kinds[WorldEventKind::RocketLaunched] == kinds[WorldEventKind::RocketHit] +
                                                       kinds[WorldEventKind::RocketExploded] +
                                                       kinds[WorldEventKind::RocketExpired]);
    // Health: 10 per hit, never below 0.
    const double health = world.avatar(walker)->health + world.avatar(stander)->health;
    CHECK(health >= 0.0);
    CHECK(200.0 - health == Approx(health_lost));
}

TEST_CASE("World: a rocket's sweep places only the avatars whose box for the step it meets") {
    const Scene field = feint::test::shippedScene("open_field");
    feint::world::WorldSettings settings;
    settings.max_avatars = 100;
    World world(field, feint::test::library(), feint::test::volumes(), settings);
    // A 10 x 10 crowd standing 3 m apart (x, z from 0 to 27 m).
    for (int i = 0; i < 100; ++i) {
        REQUIRE(world.spawnAvatar(
            {{3.0f * static_cast<float>(i % 10), 3.0f * static_cast<float>(i / 10)}, 0.0f}, 13));
    }
    // Over the crowd's heads, across it: no avatar's frame is placed.
    world.launchRocket({-5.0f, 6.0f, 13.5f}, {20.0f, 0.0f, 0.0f}, 2.0, 7);
    for (int k = 0; k < 120; ++k) {
        world.step(1.0 / 60.0);
    }
    CHECK(world.sweptFrames() == 0);
    // Through the first row at chest height: only its ten avatars' frames, at most once a step
    // each, and the first one in its way is hit.
    world.launchRocket({-5.0f, 1.3f, 0.0f}, {20.0f, 0.0f, 0.0f}, 2.0, 7);
    bool hit = false;
    int steps = 0;
    for (; steps < 120 && !world.rockets().empty(); ++steps) {
        world.step(1.0 / 60.0);
        for (const WorldEvent& e : world.drainEvents()) {
            hit = hit || e.kind == WorldEventKind::RocketHit;
        }
    }
    CHECK(hit);
    CHECK(world.sweptFrames() > 0);
    CHECK(world.sweptFrames() <= 2 * steps);  // the row's nearest one or two, not the crowd
}

TEST_CASE("World: the hash does not depend on the pools' capacities") {
    // A room sizes its pools from its scenario, the lab keeps the defaults: the same run must
    // hash alike in both (feint-lab run --record, feint-server --replay).
    feint::world::WorldSettings small;
    small.max_avatars = 4;
    small.max_rockets = 16;
    feint::world::WorldSettings large;
    large.max_avatars = 1024;
    large.max_rockets = 5000;
    const std::uint64_t h = runScenario(2024u, 300, nullptr);
    CHECK(runScenario(2024u, 300, nullptr, small) == h);
    CHECK(runScenario(2024u, 300, nullptr, large) == h);
    CHECK(runScenario(2025u, 300, nullptr, large) != h);
}

TEST_CASE("World: the same seed and inputs give the same hash, side by side and golden") {
    std::vector<std::uint64_t> a;
    std::vector<std::uint64_t> b;
    runScenario(2024u, 900, &a);
    runScenario(2024u, 900, &b);
    CHECK(a == b);
    std::vector<std::uint64_t> c;
    runScenario(2025u, 900, &c);
    CHECK(a.back() != c.back());
    // Golden: recorded on the release build; the asan build must agree. Changing the world's
    // rules, the arena, the synthetic library or the launcher changes it on purpose (last:
    // values are mixed in a word at a time, not a byte).
    CHECK(a.back() == 0x7a7e625ec83610a8ull);
}
