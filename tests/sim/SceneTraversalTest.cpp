// The avatar control system of thesis 6.2.2 and 6.2.3 end to end: with the command forward the
// avatar gets past each obstacle of scenes A-D by itself, and the maze route is followed to its
// goal, with zero collisions. Node budgets: the results are deterministic.

#include "SceneFixture.h"
#include "motion/MotionGraph.h"
#include "sim/RouteFollower.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <tuple>

using namespace feint;
using feint::test::clipsUsed;

namespace {

sim::SimulationSettings commandSettings() {
    sim::SimulationSettings s;
    s.budget.nodes_per_tick = 60;
    return s;
}

struct Outcome {
    bool reached = false;
    double beyond_m = 0.0;  // how far past the obstacles' far edge the avatar got
    double x_m = 0.0;       // where it got to across the forward axis
    sim::AvatarStats stats;
};

// Runs the command forward until the avatar stands 3 m beyond the far edge of every obstacle
// (or time runs out).
Outcome runForward(const std::string& scene_name, double max_time_s) {
    test::SceneRun run(scene_name, commandSettings());
    const world::Scene& scene = run.scene;
    const world::SpawnPoint& spawn = scene.spawnPoints().front();
    const world::AvatarHandle avatar = *run.sim.addAvatar(spawn.placement);
    run.sim.setCommand(avatar, world::Command::Forward);
    // The obstacles' far edge along the forward axis (+Z in every scene of this test).
    float far_edge = -1e9f;
    for (const world::Box& b : scene.staticBoxes()) {
        far_edge = std::max(far_edge, b.box.max.z);
    }
    for (const world::MovingObject& m : scene.movingObjects()) {
        far_edge = std::max(far_edge, m.sweptBound().max.z);
    }
    Outcome out;
    while (run.sim.world().time() < max_time_s) {
        run.sim.tick();
        const motion::Placement p = *run.sim.placementOf(avatar);
        out.beyond_m = p.position.y - far_edge;
        out.x_m = p.position.x;
        if (out.beyond_m >= 3.0) {
            out.reached = true;
            break;
        }
    }
    out.stats = *run.sim.stats(avatar);
    return out;
}

bool usedAny(const sim::AvatarStats& stats, std::initializer_list<int> clips) {
    for (int c : clips) {
        if (stats.clips_used.count(c) != 0) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST_CASE("Scene A (table and chair): forward, the avatar detours with no collision") {
    const Outcome o = runForward("table_chair", 60.0);
    INFO("clips: " << clipsUsed(o.stats));
    CHECK(o.reached);
    CHECK(o.stats.collision_ticks == 0);
}

TEST_CASE("Scene B (revolving door): forward, the avatar passes through with no collision") {
    const Outcome o = runForward("revolving_door", 60.0);
    INFO("clips: " << clipsUsed(o.stats));
    CHECK(o.reached);
    CHECK(o.stats.collision_ticks == 0);
}

TEST_CASE("Scene C (narrow gap): forward, the avatar side-steps through with no collision") {
    const Outcome o = runForward("narrow_gap", 60.0);
    INFO("clips: " << clipsUsed(o.stats));
    CHECK(o.reached);
    CHECK(o.stats.collision_ticks == 0);
    CHECK(usedAny(o.stats, {19, 20}));  // walk sideway left / right
}

TEST_CASE("Scene D (office desk): forward, the avatar crawls under with no collision") {
    const Outcome o = runForward("office_desk", 60.0);
    INFO("clips: " << clipsUsed(o.stats));
    CHECK(o.reached);
    CHECK(o.stats.collision_ticks == 0);
    // Straight under the desk (4 m wide, centred on x = 0), not through the opening 7-9 m to
    // its left: walk to crawl, crawl forward, crawl to walk.
    CHECK(std::abs(o.x_m) < 2.0);
    CHECK(usedAny(o.stats, {10}));
    CHECK(usedAny(o.stats, {11}));
    CHECK(usedAny(o.stats, {12}));
}

TEST_CASE("Maze: following the fixed route by the four commands reaches the goal") {
    test::SceneRun run("maze", commandSettings());
    const world::Scene& scene = run.scene;
    const world::AvatarHandle avatar = *run.sim.addAvatar(scene.spawnPoints().front().placement);
    sim::RouteFollower follower(*scene.route("fixed"), scene.forward());
    const world::Goal& goal = scene.goals().front();
    bool reached = false;
    std::optional<world::Command> last;
    while (!reached && run.sim.world().time() < 180.0) {
        const motion::Placement p = *run.sim.placementOf(avatar);
        const std::optional<world::Command> command = follower.update(p.position);
        if (command != last) {
            run.sim.setCommand(avatar, command);
            last = command;
        }
        run.sim.tick();
        reached = goal.reachedBy(run.sim.placementOf(avatar)->position);
    }
    INFO("clips: " << clipsUsed(*run.sim.stats(avatar)));
    CHECK(reached);
    CHECK(run.sim.stats(avatar)->collision_ticks == 0);
}

namespace {

/// Scene C with its gap (and walls) moved across the forward line.
world::Scene narrowGapMoved(float dx) {
    std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/scenes/narrow_gap.json");
    nlohmann::json doc = nlohmann::json::parse(in);
    for (auto& object : doc["objects"]) {
        for (auto& box : object["boxes"]) {
            box["min"][0] = std::max(-12.0f, box["min"][0].get<float>() + dx);
            box["max"][0] = std::min(12.0f, box["max"][0].get<float>() + dx);
        }
    }
    return world::Scene::parse(doc, "narrow gap moved");
}

}  // namespace

TEST_CASE("Scene C moved 0.2 m: warped steps line the body up with the gap, the thesis' cannot") {
    const world::Scene scene = narrowGapMoved(0.2f);
    const auto run = [&](motion::MotionGraphKind kind) {
        const motion::MotionGraph graph(test::defaultLibrary(), motion::MotionGraphSettings{kind});
        const world::ClipVolumes volumes(graph.pieces());
        sim::SimulationSettings settings = commandSettings();
        settings.budget.nodes_per_tick = 1075;  // the lab's scenes budget
        sim::Simulation sim(scene, graph, volumes, settings);
        const world::AvatarHandle avatar = *sim.addAvatar(scene.spawnPoints().front().placement);
        sim.setCommand(avatar, world::Command::Forward);
        bool reached = false;
        while (!reached && sim.world().time() < 60.0) {
            sim.tick();
            reached = sim.placementOf(avatar)->position.y > 9.0f;
        }
        const sim::AvatarStats stats = *sim.stats(avatar);
        const planner::MotionTree* tree = sim.tree(avatar);
        return std::make_tuple(reached, stats, tree->counters().widened_nodes);
    };
    const auto [thesis_passed, thesis_stats, thesis_widened] = run(motion::MotionGraphKind::Thesis);
    const auto [warps_passed, warps_stats, warps_widened] = run(motion::MotionGraphKind::Warps);
    CHECK_FALSE(thesis_passed);
    CHECK(thesis_widened == 0);
    CHECK(thesis_stats.warped_clips == 0);
    CHECK(warps_passed);
    CHECK(warps_stats.collision_ticks == 0);
    CHECK(warps_stats.warped_clips > 0);
    CHECK(warps_widened > 0);
}
