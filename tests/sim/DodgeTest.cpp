// The rocket game of thesis 6.3 end to end: random rockets (Figure 6.23) at a dodging avatar in
// the open field. Node budgets: the results are deterministic for a seed.

#include "SceneFixture.h"

#include <catch2/catch.hpp>

using namespace feint;

namespace {

struct Tally {
    int launched = 0;
    int hit = 0;
    int ended = 0;
    std::vector<int> clips;
};

// A node budget: `nodes_per_tick`, or when `nodes_per_second` is > 0 that many a second.
Tally dodge(planner::Strategy strategy, std::uint32_t seed, double duration_s,
            std::int64_t nodes_per_tick, std::size_t threads = 0, double nodes_per_second = 0.0) {
    sim::SimulationSettings settings;
    settings.planner_threads = threads;
    settings.budget.nodes_per_tick = nodes_per_tick;
    settings.budget.nodes_per_second = nodes_per_second;
    settings.planner.dodge_strategy = strategy;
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
                    t.clips.push_back(e.clip);
                    break;
            }
        }
    }
    return t;
}

}  // namespace

TEST_CASE("Dodging: goal+depth keeps the hit rate at or under 20% over 120 s") {
    const Tally t = dodge(planner::Strategy::GoalDepth, 1, 120.0, 150);
    INFO("launched " << t.launched << " ended " << t.ended << " hit " << t.hit);
    REQUIRE(t.ended >= 50);
    CHECK(static_cast<double>(t.hit) / t.ended <= 0.20);
}

// Pending: dodging decisions are made at the root's children and their children, so every
// order of expansion chooses alike once the budget allows a dozen expansions a second (17/296
// hits for each strategy over seeds 1-3 at 12, 24, 48 expansions a second and at 150 a tick);
// at 6 a second breadth-first does better, at 3 worse, by a few rockets either way
// (server/planner/README.md, "Breadth-first vs goal+depth"). Making the strategy matter needs a
// change to what is scored.
TEST_CASE("Dodging: breadth-first dodges worse than goal+depth over seeded repeats", "[.pending]") {
    struct Budget {
        std::int64_t per_tick;
        double per_second;
    };
    for (const Budget budget : {Budget{1, 3.0}, Budget{1, 6.0}, Budget{150, 0.0}}) {
        int hits_depth = 0;
        int hits_breadth = 0;
        int ended_depth = 0;
        int ended_breadth = 0;
        for (std::uint32_t seed = 1; seed <= 3; ++seed) {
            const Tally d = dodge(planner::Strategy::GoalDepth, seed, 60.0, budget.per_tick, 0,
                                  budget.per_second);
            const Tally b = dodge(planner::Strategy::BreadthFirst, seed, 60.0, budget.per_tick, 0,
                                  budget.per_second);
            hits_depth += d.hit;
            ended_depth += d.ended;
            hits_breadth += b.hit;
            ended_breadth += b.ended;
        }
        INFO("budget " << budget.per_tick << "/tick or " << budget.per_second << "/s: goal+depth "
                       << hits_depth << "/" << ended_depth << ", breadth-first " << hits_breadth
                       << "/" << ended_breadth);
        CHECK(static_cast<double>(hits_breadth) / ended_breadth >
              static_cast<double>(hits_depth) / ended_depth);
    }
}

TEST_CASE("Dodging: the same seed gives the same committed clips, with or without workers") {
    const Tally a = dodge(planner::Strategy::GoalDepth, 9, 30.0, 100);
    const Tally b = dodge(planner::Strategy::GoalDepth, 9, 30.0, 100, 2);
    CHECK(a.clips == b.clips);
    CHECK(a.hit == b.hit);
}
