// The rocket game of thesis 6.3 end to end: random rockets (Figure 6.23) at a dodging avatar in
// the open field. Node budgets: the results are deterministic for a seed.

#include "SceneFixture.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace feint;

namespace {

struct Tally {
    int launched = 0;
    int hit = 0;
    int ended = 0;
    std::vector<int> clips;
};

// Random rockets (seeded) at one avatar in the open field for `duration_s`, tallied.
Tally dodge(sim::SimulationSettings settings, std::uint32_t seed, double duration_s) {
    settings.count_collisions = false;
    test::SceneRun run("open_field", settings);
    const world::AvatarHandle avatar =
        *run.sim.addAvatar(run.scene.spawnPoints().front().placement);
    world::RocketLauncherSettings launcher;  // Figure 6.25 A: pitch 0, dist 30, r 20
    launcher.pitch_deg = 0.0;
    launcher.dist_m = 30.0;
    launcher.speed_mps = 20.0;
    launcher.max_alive = 5;
    launcher.seed = seed;
    run.sim.addLauncher(launcher, avatar);
    Tally t;
    while (run.sim.world().time() < duration_s) {
        run.sim.tick();
        for (const world::WorldEvent& e : run.sim.events()) {
            switch (e.kind) {
                case world::WorldEventKind::RocketLaunched:
                    ++t.launched;
                    break;
                case world::WorldEventKind::RocketHit:
                    ++t.hit;
                    ++t.ended;
                    break;
                case world::WorldEventKind::RocketExploded:
                case world::WorldEventKind::RocketExpired:
                    ++t.ended;
                    break;
                case world::WorldEventKind::SegmentAppended:
                case world::WorldEventKind::MotionRestarted:
                    t.clips.push_back(e.clip);
                    break;
            }
        }
    }
    return t;
}

Tally dodge(planner::Strategy strategy, std::uint32_t seed, double duration_s,
            std::int64_t nodes_per_tick, std::size_t threads = 0) {
    sim::SimulationSettings settings;
    settings.planner_threads = threads;
    settings.budget.nodes_per_tick = nodes_per_tick;
    settings.planner.dodge_strategy = strategy;
    return dodge(settings, seed, duration_s);
}

}  // namespace

TEST_CASE("Dodging: goal+depth keeps the hit rate at or under 20% over 120 s") {
    const Tally t = dodge(planner::Strategy::GoalDepth, 1, 120.0, 150);
    INFO("launched " << t.launched << " ended " << t.ended << " hit " << t.hit);
    REQUIRE(t.ended >= 50);
    CHECK(static_cast<double>(t.hit) / t.ended <= 0.20);
}

// Figure 6.26's breadth-first worse than goal+depth. It shows where the thesis' trees are judged
// by their leaves (no common horizon: a leaf that ends before a rocket arrives looks unhurt)
// and the budget is too small for breadth-first to reach past the rockets' arrival: 6
// expansions a second (one every tenth tick). With Feint's common horizon the same budget
// dodges alike in both orders, and from 12 expansions a second on every order ties with
// either analysis: dodging is decided at the root's children and their children
// (server/planner/decisions/002-horizons-idling-reaction-latency.md).
TEST_CASE("Dodging: breadth-first dodges worse than goal+depth over seeded repeats") {
    const auto rate = [](planner::Strategy strategy, bool common_horizon) {
        int hits = 0;
        int ended = 0;
        for (std::uint32_t seed = 1; seed <= 3; ++seed) {
            sim::SimulationSettings settings;
            settings.budget.nodes_per_second = 6.0;
            settings.planner.dodge_strategy = strategy;
            settings.planner.common_horizon = common_horizon;
            const Tally t = dodge(settings, seed, 60.0);
            hits += t.hit;
            ended += t.ended;
        }
        REQUIRE(ended >= 200);
        return static_cast<double>(hits) / ended;
    };
    const double depth_at_leaves = rate(planner::Strategy::GoalDepth, false);
    const double breadth_at_leaves = rate(planner::Strategy::BreadthFirst, false);
    INFO("judged at the leaves: goal+depth " << depth_at_leaves << ", breadth-first "
                                             << breadth_at_leaves);
    CHECK(breadth_at_leaves > 2.0 * depth_at_leaves);
    CHECK(depth_at_leaves <= 0.20);
    const double depth = rate(planner::Strategy::GoalDepth, true);
    const double breadth = rate(planner::Strategy::BreadthFirst, true);
    INFO("with the common horizon: goal+depth " << depth << ", breadth-first " << breadth);
    CHECK(std::abs(breadth - depth) < 0.05);
}

TEST_CASE("Dodging: the same seed gives the same committed clips, with or without workers") {
    const Tally a = dodge(planner::Strategy::GoalDepth, 9, 30.0, 100);
    const Tally b = dodge(planner::Strategy::GoalDepth, 9, 30.0, 100, 2);
    CHECK(a.clips == b.clips);
    CHECK(a.hit == b.hit);
}
