#pragma once

#include "planner/PlannerSettings.h"
#include "world/World.h"

#include <cstdint>

namespace feint::sim {

/// How much each avatar may plan per tick.
struct PlanBudgetSettings {
    /// Node expansions per avatar per tick (reproducible). Used when wall_clock_s is 0.
    std::int64_t nodes_per_tick = 200;
    /// Wall-clock seconds per avatar per tick (as the thesis' "thinking time per frame"); 0 to
    /// use the node budget.
    double wall_clock_s = 0.0;
};

/// Settings of a simulation: the world's, the planner's, the tick rate and the budget.
struct SimulationSettings {
    double tick_hz = 60.0;
    world::WorldSettings world;
    planner::PlannerSettings planner;
    PlanBudgetSettings budget;
    /// Check every avatar's played frame against the scene each tick and count collisions
    /// (ground truth for tests and the lab; costs 16 box queries per avatar per tick).
    bool count_collisions = true;
};

}  // namespace feint::sim
