// Avatars as obstacles to each other's trees (PlannerSettings::avoid_avatars), through the
// simulation with node budgets: the same run every time.

#include "SceneFixture.h"

#include "sim/Simulation.h"

#include <catch2/catch.hpp>

#include <string>

using namespace feint;

namespace {

struct Walk {
    std::int64_t overlap_ticks = 0;  ///< the walker's ticks inside the stander
    float walked_m = 0.0f;           ///< how far along +z the walker got
    std::int64_t rechecks = 0;
};

// A walker told forward, a stander 3 m ahead in its path, 20 s.
Walk walkPast(bool avoid) {
    static const world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/open_field.json");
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
