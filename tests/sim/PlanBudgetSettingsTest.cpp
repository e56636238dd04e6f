// The plan phase's budgets (sim::PlanBudgetSettings) through the real simulation.

#include "SceneFixture.h"

#include <catch2/catch.hpp>

using namespace feint;

TEST_CASE("Plan budget: expansions per second accrue tick by tick, below one a tick too") {
    for (const double per_second : {10.0, 45.0}) {
        sim::SimulationSettings settings;
        settings.budget.nodes_per_second = per_second;
        settings.count_collisions = false;
        test::SceneRun run("open_field", settings);
        const motion::Placement spawn = run.scene.spawnPoints().front().placement;
        REQUIRE(run.sim.addAvatar(spawn));
        REQUIRE(run.sim.addAvatar({{spawn.position.x + 5.0f, spawn.position.y}, 0.0f}));
        // 10 a second is one expansion every sixth tick; 45 is 0.75 a tick. After 6 s (360
        // ticks at 60 Hz) each of the two avatars has spent exactly 6 s worth.
        for (int tick = 1; tick <= 360; ++tick) {
            run.sim.tick();
            if (tick == 5) {
                CHECK(run.sim.expansions() == (per_second == 10.0 ? 0 : 2 * 3));
            }
        }
        CHECK(run.sim.expansions() == static_cast<std::int64_t>(2 * 6 * per_second));
    }
}
