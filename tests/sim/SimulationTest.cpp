// Knockouts in the simulation (sim::Simulation::knockOut, respawn): a knocked-out avatar plays
// its knockout clips where it stood and plans nothing; a respawn starts it over elsewhere.

#include "SceneFixture.h"
#include "world/AvatarCollision.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

using namespace feint;

namespace {

int clipNamed(const std::string& name) {
    for (const motion::Clip& clip : test::defaultLibrary().clips()) {
        if (clip.name == name) {
            return clip.id;
        }
    }
    FAIL("the default library has no clip named " << name);
    return 0;
}

/// Settings of the tests whose avatars see each other: 20 expansions a tick, avoidance on.
sim::SimulationSettings avoiding() {
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = 20;
    settings.planner.avoid_avatars = true;
    return settings;
}

/// A tenth of a second: the avatars added have committed and the forecast holds them.
void settle(test::SceneRun& run) {
    for (int t = 0; t < 6; ++t) {
        run.sim.tick();
    }
}

}  // namespace

TEST_CASE("Simulation: a knocked-out avatar collapses where it stands, lies and plans nothing") {
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = 40;
    test::SceneRun run("open_field", settings);
    const motion::Placement spawn = run.scene.spawnPoints().front().placement;
    const world::AvatarHandle down = *run.sim.addAvatar(spawn);
    motion::Placement beside = spawn;
    beside.position.x += 4.0f;
    const world::AvatarHandle other = *run.sim.addAvatar(beside);
    run.sim.setCommand(down, world::Command::Forward);
    run.sim.setCommand(other, world::Command::Forward);
    while (run.sim.world().time() < 2.0) {
        run.sim.tick();
    }
    const int collapse = clipNamed("Collapse");
    const motion::Placement where = *run.sim.placementOf(down);
    REQUIRE(run.sim.knockOut(down, collapse));
    CHECK(run.sim.knockedOut(down));
    CHECK_FALSE(run.sim.knockedOut(other));
    CHECK_FALSE(run.sim.knockOut(down, collapse));  // once
    // The collapse starts now where it stood, and is in the last tick's events.
    const world::Avatar& a = *run.sim.world().avatar(down);
    CHECK(a.segments.back().clip == collapse);
    CHECK(a.segments.back().start_time_s == Approx(run.sim.world().time()));
    CHECK(a.segments.back().placement.position.x == Approx(where.position.x));
    CHECK(a.segments.back().placement.position.y == Approx(where.position.y));
    bool restarted = false;
    for (const world::WorldEvent& e : run.sim.events()) {
        restarted |= e.kind == world::WorldEventKind::MotionRestarted && e.avatar == down;
    }
    CHECK(restarted);
    // Four seconds on: only knockout clips, no commit of its tree; the other walks on. A
    // launcher aimed at it holds its fire.
    world::RocketLauncherSettings launcher;
    launcher.seed = 7;
    run.sim.addLauncher(launcher, down);
    const auto launches = [&] {
        int n = 0;
        for (const world::WorldEvent& e : run.sim.events()) {
            n += e.kind == world::WorldEventKind::RocketLaunched ? 1 : 0;
        }
        return n;
    };
    int launched = 0;
    const std::int64_t commits = run.sim.stats(down)->commits;
    const std::int64_t other_commits = run.sim.stats(other)->commits;
    const double knocked_s = run.sim.world().time();
    while (run.sim.world().time() < knocked_s + 4.0) {
        run.sim.tick();
        launched += launches();
        for (const motion::MotionSegment& s : run.sim.world().avatar(down)->segments) {
            if (s.start_time_s >= knocked_s - 1e-9) {
                CHECK(test::defaultLibrary().clip(s.clip).knockout);
            }
        }
    }
    CHECK(run.sim.stats(down)->commits == commits);
    CHECK(launched == 0);
    CHECK(run.sim.stats(other)->commits > other_commits);
    const motion::Placement lying = *run.sim.placementOf(down);
    CHECK(glm::distance(lying.position, where.position) < 1.5f);

    // The respawn: standing at its spawn with full health, planning (and walking) again.
    REQUIRE(run.sim.respawn(down, spawn, clipNamed("Stand")));
    CHECK_FALSE(run.sim.knockedOut(down));
    REQUIRE(run.sim.world().avatar(down)->segments.size() == 1);
    CHECK(run.sim.world().avatar(down)->health == run.sim.world().settings().initial_health);
    const double respawned_s = run.sim.world().time();
    while (run.sim.world().time() < respawned_s + 3.0) {
        run.sim.tick();
        launched += launches();
    }
    CHECK(launched > 0);
    CHECK(run.sim.stats(down)->commits > commits);
    CHECK(glm::distance(run.sim.placementOf(down)->position, spawn.position) > 0.5f);
}

TEST_CASE("Simulation: a knocked-out avatar facing a wall falls the other way") {
    // A wall 0.6 m in front of the spawn (yaw 0 faces +Z): the collapse's metre forward would
    // go through it.
    const nlohmann::json doc = {
        {"format", "feint-scene"},
        {"version", 1},
        {"name", "wall"},
        {"bounds", {{"min", {-20, -20}}, {"max", {20, 20}}}},
        {"objects",
         {{{"name", "wall"},
           {"kind", "static"},
           {"boxes", {{{"part", "body"}, {"min", {-3, 0, 0.6}}, {"max", {3, 2, 0.8}}}}}}}},
        {"spawns", {{{"name", "start"}, {"position", {0, 0}}}}}};
    const world::Scene scene = world::Scene::parse(doc, "wall");
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = 20;
    sim::Simulation sim(scene, test::defaultLibrary(), test::defaultVolumes(), settings);
    const world::AvatarHandle a = *sim.addAvatar(motion::Placement{});
    sim.tick();
    const int collapse = clipNamed("Collapse");
    CHECK(world::firstCollidingFrame(scene, test::defaultVolumes(), collapse, motion::Placement{},
                                     sim.world().time(), 0,
                                     test::defaultLibrary().clip(collapse).frameCount()));
    REQUIRE(sim.knockOut(a, collapse));
    const motion::MotionSegment& fall = sim.world().avatar(a)->segments.back();
    CHECK(std::abs(std::abs(fall.placement.yaw) - 1.5707963f) < 1e-3f);
    CHECK_FALSE(world::firstCollidingFrame(scene, test::defaultVolumes(), collapse, fall.placement,
                                           fall.start_time_s, 0,
                                           test::defaultLibrary().clip(collapse).frameCount()));
}

TEST_CASE(
    "Simulation: a knocked-out avatar falls clear of a neighbour standing where it would fall") {
    // Two avatars that see each other, 1.2 m apart: the collapse's metre forward (yaw 0 faces
    // +Z) would fall onto the one in front.
    test::SceneRun run("open_field", avoiding());
    const motion::Placement spawn = run.scene.spawnPoints().front().placement;
    motion::Placement facing = spawn;
    facing.yaw = 0.0f;
    const world::AvatarHandle down = *run.sim.addAvatar(facing);
    motion::Placement ahead = facing;
    ahead.position.y += 1.2f;
    const world::AvatarHandle other = *run.sim.addAvatar(ahead);
    settle(run);
    const int collapse = clipNamed("Collapse");
    const motion::Placement where = *run.sim.placementOf(down);
    REQUIRE(std::abs(where.yaw) < 0.05f);
    // Fallen forward, it would lie in the other's reservation; anywhere else, not.
    CHECK_FALSE(run.sim.placeIsClear(down, *run.sim.placementOf(other), clipNamed("Stand")));
    REQUIRE(run.sim.knockOut(down, collapse));
    const motion::MotionSegment& fall = run.sim.world().avatar(down)->segments.back();
    CHECK(std::abs(motion::wrapAngle(fall.placement.yaw - where.yaw)) > 1.0f);
    std::int64_t overlaps = 0;
    while (run.sim.world().time() < 4.0) {
        run.sim.tick();
        overlaps += run.sim.lastProfile().overlap_ticks;
    }
    CHECK(overlaps == 0);
    CHECK(run.sim.knockedOut(down));
    // A respawn where the other stands is not clear; one well away from it is.
    const motion::Placement stands = *run.sim.placementOf(other);
    CHECK_FALSE(run.sim.placeIsClear(down, stands, clipNamed("Stand")));
    motion::Placement away = stands;
    away.position.x += 5.0f;
    CHECK(run.sim.placeIsClear(down, away, clipNamed("Stand")));
    CHECK(run.sim.crowdedKnockouts() == 0);
}

namespace {

/// An avatar facing +Z with a neighbour 1.2 m away at each of the 8 headings a collapse may
/// take, each facing away from it; returns them, the one ahead first.
std::vector<world::AvatarHandle> surround(test::SceneRun& run, world::AvatarHandle& centre_avatar) {
    motion::Placement centre = run.scene.spawnPoints().front().placement;
    centre.yaw = 0.0f;
    centre_avatar = *run.sim.addAvatar(centre);
    std::vector<world::AvatarHandle> around;
    for (int k = 0; k < 8; ++k) {
        const float heading = static_cast<float>(k) * 0.785398163f;
        motion::Placement p = centre;
        p.position += 1.2f * glm::vec2(std::sin(heading), std::cos(heading));
        p.yaw = heading;
        around.push_back(*run.sim.addAvatar(p));
    }
    settle(run);
    return around;
}

bool collapsed(const test::SceneRun& run, world::AvatarHandle avatar) {
    return test::defaultLibrary()
        .clip(run.sim.world().avatar(avatar)->segments.back().clip)
        .knockout;
}

}  // namespace

TEST_CASE(
    "Simulation: a knockout with a neighbour every way it could fall staggers, and falls "
    "crowded when none gives way") {
    sim::SimulationSettings settings = avoiding();
    settings.count_overlaps = true;
    test::SceneRun run("open_field", settings);
    world::AvatarHandle down;
    surround(run, down);
    const motion::Placement where = *run.sim.placementOf(down);
    REQUIRE(run.sim.knockOut(down, clipNamed("Collapse")));
    CHECK(run.sim.knockedOut(down));
    CHECK_FALSE(run.sim.knockOut(down, clipNamed("Collapse")));  // once
    CHECK(run.sim.staggeredKnockouts() == 1);
    CHECK(run.sim.crowdedKnockouts() == 0);
    // It stands on where it stood (its way to rest) until its time is up, then falls.
    const double knocked_s = run.sim.world().time();
    std::int64_t overlaps_standing = 0;
    while (!collapsed(run, down) &&
           run.sim.world().time() < knocked_s + sim::Simulation::kMostStaggerS + 0.1) {
        CHECK(glm::distance(run.sim.placementOf(down)->position, where.position) < 0.05f);
        run.sim.tick();
        overlaps_standing += run.sim.lastProfile().overlap_ticks;
    }
    CHECK(overlaps_standing == 0);
    REQUIRE(collapsed(run, down));
    CHECK(run.sim.world().time() >= knocked_s + sim::Simulation::kMostStaggerS - 1e-6);
    CHECK(run.sim.crowdedKnockouts() == 1);
}

TEST_CASE(
    "Simulation: a staggering knockout falls the way a neighbour leaves clear, inside no one") {
    sim::SimulationSettings settings = avoiding();
    settings.count_overlaps = true;
    test::SceneRun run("open_field", settings);
    world::AvatarHandle down;
    const std::vector<world::AvatarHandle> around = surround(run, down);
    REQUIRE(run.sim.knockOut(down, clipNamed("Collapse")));
    REQUIRE_FALSE(collapsed(run, down));
    // The neighbour ahead walks away; the way forward clears before the stagger's time is up.
    run.sim.setCommand(around.front(), world::Command::Forward);
    const double knocked_s = run.sim.world().time();
    std::int64_t overlaps = 0;
    std::optional<motion::MotionSegment> fall;
    while (run.sim.world().time() < knocked_s + 5.0) {
        run.sim.tick();
        overlaps += run.sim.lastProfile().overlap_ticks;
        if (!fall && collapsed(run, down)) {
            fall = run.sim.world().avatar(down)->segments.back();
        }
    }
    REQUIRE(fall);
    CHECK(fall->start_time_s < knocked_s + sim::Simulation::kMostStaggerS - 1e-6);
    CHECK(std::abs(motion::wrapAngle(fall->placement.yaw)) < 0.05f);  // forward, +Z
    CHECK(run.sim.crowdedKnockouts() == 0);
    CHECK(overlaps == 0);
}

TEST_CASE("Simulation: avatars knocked out in the same moment fall clear of each other's fall") {
    // Face to face 2.5 m apart: each alone could fall forward, clear of the other standing, but
    // the two falls forward would meet. The second knockout sees the first's fall (before it
    // did, the two lay inside each other for 272 avatar-ticks).
    sim::SimulationSettings settings = avoiding();
    settings.count_overlaps = true;
    test::SceneRun run("open_field", settings);
    motion::Placement first = run.scene.spawnPoints().front().placement;
    first.yaw = 0.0f;  // faces +Z
    motion::Placement second = first;
    second.position.y += 2.5f;
    second.yaw = 3.14159265f;  // faces the first
    const world::AvatarHandle a = *run.sim.addAvatar(first);
    const world::AvatarHandle b = *run.sim.addAvatar(second);
    settle(run);
    const int collapse = clipNamed("Collapse");
    const motion::Placement b_at = *run.sim.placementOf(b);
    REQUIRE(run.sim.knockOut(a, collapse));
    const motion::MotionSegment a_fall = run.sim.world().avatar(a)->segments.back();
    REQUIRE(run.sim.knockOut(b, collapse));
    const motion::MotionSegment& b_fall = run.sim.world().avatar(b)->segments.back();
    // The first fell forward (nothing in its way); the second not onto it.
    CHECK(std::abs(motion::wrapAngle(a_fall.placement.yaw - first.yaw)) < 0.05f);
    CHECK(std::abs(motion::wrapAngle(b_fall.placement.yaw - b_at.yaw)) > 0.5f);
    std::int64_t overlaps = 0;
    while (run.sim.world().time() < 3.0) {
        run.sim.tick();
        overlaps += run.sim.lastProfile().overlap_ticks;
    }
    CHECK(overlaps == 0);
    CHECK(run.sim.crowdedKnockouts() == 0);
}

TEST_CASE(
    "Simulation: a respawn sees the respawns of the same moment: two never stand up in "
    "one place") {
    test::SceneRun run("open_field", avoiding());
    motion::Placement spawn = run.scene.spawnPoints().front().placement;
    motion::Placement left = spawn;
    left.position.x -= 4.0f;
    motion::Placement right = spawn;
    right.position.x += 4.0f;
    const world::AvatarHandle a = *run.sim.addAvatar(left);
    const world::AvatarHandle b = *run.sim.addAvatar(right);
    settle(run);
    const int stand = clipNamed("Stand");
    REQUIRE(run.sim.placeIsClear(a, spawn, stand));
    REQUIRE(run.sim.placeIsClear(b, spawn, stand));
    REQUIRE(run.sim.respawn(a, spawn, stand));
    // Between two builds of the forecast, the first now stands where it did not before.
    CHECK_FALSE(run.sim.placeIsClear(b, spawn, stand));
    motion::Placement beside = spawn;
    beside.position.x += 2.0f;
    CHECK(run.sim.placeIsClear(b, beside, stand));
}
