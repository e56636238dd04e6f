// Avatars as obstacles to each other's trees (PlannerSettings::avoid_avatars), through the
// simulation with node budgets: the same run every time.

#include "SceneFixture.h"

#include "motion/MotionGraph.h"
#include "sim/CrossingGroups.h"
#include "sim/Simulation.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

using namespace feint;

namespace {

const world::Scene& openField() {
    static const world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/open_field.json");
    return scene;
}

struct Walk {
    std::int64_t overlap_ticks = 0;  ///< the walker's ticks inside the stander
    float walked_m = 0.0f;           ///< how far along +z the walker got
    std::int64_t rechecks = 0;
};

// A walker told forward, a stander 3 m ahead in its path, 20 s.
Walk walkPast(bool avoid) {
    const world::Scene& scene = openField();
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = 40;
    settings.planner.avoid_avatars = avoid;
    sim::Simulation sim(scene, test::defaultLibrary(), test::defaultVolumes(), settings);
    const auto walker = *sim.addAvatar({{0.0f, 0.0f}, 0.0f});
    const auto stander = *sim.addAvatar({{0.0f, 3.0f}, 0.0f});
    sim.setCommand(walker, world::Command::Forward);
    sim.runUntil(20.0);
    Walk w;
    w.overlap_ticks = sim.stats(walker)->overlap_ticks;
    w.walked_m = sim.placementOf(walker)->position.y;
    w.rechecks = sim.tree(walker)->counters().avatar_rechecks +
                 sim.tree(stander)->counters().avatar_rechecks;
    return w;
}

// A corridor along +z, `width_m` between its walls, open at both ends.
world::Scene corridor(float width_m) {
    const float x = 0.5f * width_m;
    const nlohmann::json doc = {
        {"format", "feint-scene"},
        {"version", 1},
        {"name", "corridor"},
        {"bounds", {{"min", {-20, -20}}, {"max", {20, 30}}}},
        {"objects",
         {{{"name", "walls"},
           {"kind", "static"},
           {"boxes",
            {{{"part", "left"}, {"min", {x, 0, -4}}, {"max", {x + 0.3f, 2.5, 12}}},
             {{"part", "right"}, {"min", {-x - 0.3f, 0, -4}}, {"max", {-x, 2.5, 12}}}}}}}},
        {"spawns", {{{"name", "south"}, {"position", {0, 0}}}}}};
    return world::Scene::parse(doc, "corridor");
}

struct Meeting {
    std::int64_t overlap_ticks = 0;  ///< either's ticks inside the other
    float north_walker_z = 0.0f;     ///< where the one walking +z got
    float south_walker_z = 0.0f;     ///< where the one walking -z got
    std::int64_t all_collided = 0;   ///< commits with every way colliding, both trees
    std::int64_t give_ways = 0;      ///< times either gave way to the other
    std::string clips;
};

// Two walkers face to face, 8 m apart in a corridor, each told to walk on past the other
// (avoidance with its default rule of who yields).
Meeting faceToFace(float width_m, double seconds, bool give_way = true) {
    const world::Scene scene = corridor(width_m);
    sim::SimulationSettings settings;
    settings.give_way = give_way;
    settings.budget.nodes_per_tick = 40;
    settings.planner.avoid_avatars = true;
    sim::Simulation sim(scene, test::defaultLibrary(), test::defaultVolumes(), settings);
    const auto north = *sim.addAvatar({{0.0f, 0.0f}, 0.0f});
    const auto south = *sim.addAvatar({{0.0f, 8.0f}, 3.14159265f});
    sim.setCommand(north, world::Command::Forward);
    sim.setCommand(south, world::Command::Back);
    sim.runUntil(seconds);
    Meeting m;
    m.overlap_ticks = sim.stats(north)->overlap_ticks + sim.stats(south)->overlap_ticks;
    m.north_walker_z = sim.placementOf(north)->position.y;
    m.south_walker_z = sim.placementOf(south)->position.y;
    m.all_collided = sim.tree(north)->counters().all_collided_commits +
                     sim.tree(south)->counters().all_collided_commits;
    m.give_ways = sim.giveWays();
    m.clips = test::clipsUsed(*sim.stats(north)) + "| " + test::clipsUsed(*sim.stats(south));
    return m;
}

}  // namespace

TEST_CASE("Avoid avatars: a walker goes around an avatar in its way instead of through it") {
    const Walk blind = walkPast(false);
    const Walk seeing = walkPast(true);
    INFO("blind: " << blind.overlap_ticks << " ticks inside, " << blind.walked_m << " m");
    INFO("seeing: " << seeing.overlap_ticks << " ticks inside, " << seeing.walked_m << " m");
    CHECK(blind.overlap_ticks > 0);  // without: it walks through
    CHECK(seeing.overlap_ticks == 0);
    CHECK(seeing.walked_m > 6.0f);  // and it still gets past
    CHECK(blind.rechecks == 0);
}

TEST_CASE("Avoid avatars: face to face in a corridor, one yields and both get past") {
    const float width = GENERATE(2.0f, 2.4f, 3.2f);
    const Meeting m = faceToFace(width, 40.0);
    INFO("corridor " << width << " m: " << m.overlap_ticks << " ticks inside, north walker at "
                     << m.north_walker_z << " m, south walker at " << m.south_walker_z
                     << " m, all-collided commits " << m.all_collided << ", clips " << m.clips);
    CHECK(m.overlap_ticks == 0);
    CHECK(m.north_walker_z > 10.0f);  // past where the other started: no deadlock
    CHECK(m.south_walker_z < -2.0f);
    CHECK(m.all_collided == 0);
}

TEST_CASE(
    "Avoid avatars: in a corridor too narrow to pass, one gives way, walking back out ahead of "
    "the other, and both get past") {
    // 1.6 m: they stop face to face 0.7 m apart. Left so, they would wait on each other for
    // ever; the one that yields walks back out ahead of the other, then on its way again.
    const Meeting stuck = faceToFace(1.6f, 60.0, false);
    INFO("without giving way: " << stuck.overlap_ticks << " ticks inside, north walker at "
                                << stuck.north_walker_z << " m, south walker at "
                                << stuck.south_walker_z << " m");
    CHECK(stuck.overlap_ticks == 0);
    CHECK(stuck.north_walker_z < stuck.south_walker_z);  // still face to face
    CHECK(stuck.give_ways == 0);
    const Meeting m = faceToFace(1.6f, 150.0);
    INFO("giving way: " << m.overlap_ticks << " ticks inside, north walker at " << m.north_walker_z
                        << " m, south walker at " << m.south_walker_z << " m, gave way "
                        << m.give_ways << " times, clips " << m.clips);
    CHECK(m.overlap_ticks == 0);
    CHECK(m.give_ways > 0);
    CHECK(m.north_walker_z > 13.0f);  // out of the corridor's far end (12 m)
    CHECK(m.south_walker_z < -5.0f);  // out of its other end (-4 m), through it
}

TEST_CASE("Avoid avatars: a crowd that commits in step re-checks its trees in turns") {
    // 16 avatars 2 m apart, all told forward: they play the same clips and commit together.
    // How many trees re-check against their neighbours' new commits, at most in one tick.
    const auto largestTurn = [](int recheck_ticks) {
        const world::Scene& scene = openField();
        sim::SimulationSettings settings;
        settings.budget.nodes_per_tick = 20;
        settings.budget.avatar_recheck_ticks = recheck_ticks;
        settings.planner.avoid_avatars = true;
        sim::Simulation sim(scene, test::defaultLibrary(), test::defaultVolumes(), settings);
        for (int x = 0; x < 4; ++x) {
            for (int z = 0; z < 4; ++z) {
                const auto h = *sim.addAvatar({{2.0f * x, 2.0f * z}, 0.0f});
                sim.setCommand(h, world::Command::Forward);
            }
        }
        std::int64_t largest = 0;
        std::int64_t total = 0;
        while (sim.world().time() < 8.0) {
            sim.tick();
            largest = std::max(largest, sim.lastProfile().recheck_trees);
            total += sim.lastProfile().recheck_trees;
        }
        return std::make_pair(largest, total);
    };
    const auto [every_tick, every_tick_total] = largestTurn(1);
    const auto [in_turns, in_turns_total] = largestTurn(4);
    INFO("every tick: at most " << every_tick << " (" << every_tick_total << " in all); in turns: "
                                << in_turns << " (" << in_turns_total << ")");
    CHECK(every_tick == 16);  // in step: all of them at once
    CHECK(in_turns <= 4);     // a quarter of the trees a tick
    CHECK(in_turns > 0);
}

namespace {

struct Crossing {
    std::int64_t overlap_ticks = 0;  ///< avatar-ticks with a part inside another avatar
    std::int64_t crossings = 0;      ///< walks' ends reached (sim::CrossingGroups)
    std::int64_t overrides = 0;      ///< clips replaced by a way to rest (same-tick choices)
    std::int64_t stops = 0;          ///< commits that took the way to rest, nothing being clear
    std::int64_t unqueued = 0;       ///< avatars with no next clip due at the end
    std::int64_t give_ways = 0;      ///< times one gave way to another (Simulation::giveWay)
};

// Two groups of 20 (4 abreast, 5 deep, 1.5 m apart) walking head-on through each other in the
// open field, and back, 40 nodes a tick; `threads` workers beside the tick's own; the thesis'
// graph, or `graph` (its pieces with `volumes`).
Crossing crossGroups(bool reserve, double seconds, std::size_t threads = 0,
                     const motion::MotionGraph* graph = nullptr,
                     const world::ClipVolumes* volumes = nullptr) {
    const world::Scene& scene = openField();
    sim::SimulationSettings settings;
    settings.planner_threads = threads;
    settings.budget.nodes_per_tick = 40;
    settings.planner.avoid_avatars = true;
    settings.planner.avoid_avatars_reserve = reserve;
    std::unique_ptr<sim::Simulation> made =
        graph != nullptr ? std::make_unique<sim::Simulation>(scene, *graph, *volumes, settings)
                         : std::make_unique<sim::Simulation>(scene, test::defaultLibrary(),
                                                             test::defaultVolumes(), settings);
    sim::Simulation& sim = *made;
    sim::CrossingGroups groups(sim, sim::CrossingGroups::Settings{}, {0.0f, 0.0f}, scene.forward());
    Crossing c;
    while (sim.world().time() < seconds) {
        sim.tick();
        groups.afterTick(sim);
        c.overrides += sim.lastProfile().reserve_overrides;
        c.overlap_ticks += sim.lastProfile().overlap_ticks;
    }
    c.crossings = groups.crossings();
    c.give_ways = sim.giveWays();
    for (const auto h : groups.avatars()) {
        c.stops += sim.tree(h)->counters().reserve_stops;
        c.unqueued += sim.world().nextSegmentTime(h) ? 0 : 1;
    }
    return c;
}

}  // namespace

TEST_CASE("Avoid avatars: two groups of 20 walk through each other, never inside one another") {
    const Crossing reserved = crossGroups(true, 60.0);
    const Crossing held = crossGroups(false, 60.0);
    INFO("reservations: " << reserved.overlap_ticks << " avatar-ticks inside, "
                          << reserved.crossings << " crossings, " << reserved.give_ways
                          << " give-ways, " << reserved.overrides << " overrides, "
                          << reserved.stops << " stops");
    INFO("priorities only: " << held.overlap_ticks << " avatar-ticks inside, " << held.crossings
                             << " crossings");
    CHECK(held.overlap_ticks > 0);
    CHECK(reserved.overlap_ticks == 0);
    CHECK(reserved.crossings >= 36);  // nine in ten got through in a minute
}

TEST_CASE("Avoid avatars: the crossing comes out the same on worker threads as on one") {
    // The grid, the overlap count, the forecast, the world step's bounds and the trees are
    // taken on the pool's threads; node budgets make the outcome the same whoever takes what.
    const Crossing alone = crossGroups(true, 40.0);
    const Crossing pooled = crossGroups(true, 40.0, 2);
    CHECK(pooled.overlap_ticks == alone.overlap_ticks);
    CHECK(pooled.crossings == alone.crossings);
    CHECK(pooled.overrides == alone.overrides);
    CHECK(pooled.stops == alone.stops);
    CHECK(alone.crossings > 0);
}

TEST_CASE("Avoid avatars: reservations in the exits graph, whose clips have no way to rest") {
    // The exits graph cuts Stand into pieces that play on one another, none its own successor:
    // StopPaths finds no resting clip, so no clip has a way to rest. An avatar whose late
    // commit met a neighbour's reservation used to have its clip replaced by a way to rest of
    // no clips, leaving it nothing to play (an erase from an empty list, and the lab's crossing
    // run over the exits graph crashed); it plays what it chose instead.
    motion::MotionGraphSettings exits;
    exits.kind = motion::MotionGraphKind::Exits;
    const motion::MotionGraph graph(test::defaultLibrary(), exits);
    const world::ClipVolumes volumes(graph.pieces());
    const Crossing c = crossGroups(true, 20.0, 0, &graph, &volumes);
    INFO(c.overlap_ticks << " avatar-ticks inside, " << c.crossings << " crossings, " << c.overrides
                         << " overrides");
    CHECK(c.overrides == 0);  // nothing to play instead
    CHECK(c.unqueued == 0);   // every avatar still has its next clip
}
