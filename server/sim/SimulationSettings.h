#pragma once

#include "planner/PlannerSettings.h"
#include "world/World.h"

#include <cstdint>

namespace feint::sim {

/// How much the avatars may plan per tick.
struct PlanBudgetSettings {
    /// Node expansions per avatar per tick (reproducible). Used when wall_clock_s,
    /// total_nodes_per_tick and nodes_per_second are 0.
    std::int64_t nodes_per_tick = 200;
    /// When > 0: a per-tick total of node expansions, split equally across the avatars (at
    /// least one each).
    std::int64_t total_nodes_per_tick = 0;
    /// When > 0 (and wall_clock_s is 0): node expansions per avatar per second of simulated
    /// time, instead of a whole number a tick: each avatar's share accrues tick by tick and
    /// whole expansions are spent as they accrue (10 a second at 60 Hz is one expansion every
    /// sixth tick). Reproducible, and it reaches below one expansion a tick.
    double nodes_per_second = 0.0;
    /// Wall-clock seconds per avatar per tick (as the thesis' "thinking time per frame"); 0 to
    /// use a node budget.
    double wall_clock_s = 0.0;
    /// Scale the node budget each tick from planning's measured cost (AdaptiveBudget), so that
    /// the plan phase takes `adaptive_plan_share` of the tick period. Off for reproducible runs.
    bool adaptive = false;
    double adaptive_plan_share = 0.3;
    /// The adaptive budget never gives an avatar fewer expansions than this a second: what
    /// dodging needs (dodge hit rates hold from 6 a second up; tests/sim/DodgeTest.cpp).
    double adaptive_min_nodes_per_second = 6.0;
    /// A tree holds at most the nodes that this many seconds of the budget its avatar receives
    /// create (expansions times the library's mean successor count), between `min_tree_nodes`
    /// and the planner's node_capacity: memory follows the budget. 0: the full capacity.
    /// Node budgets only (a wall-clock budget gets the full capacity).
    double tree_seconds = 0.5;
    int min_tree_nodes = 512;
    /// The nodes all the trees may hold together (64 bytes a node): a tree's limit is at most
    /// its share, and at least min_tree_nodes, so that a crowd's memory stays bounded whatever
    /// its budget (768 a tree at 1024 avatars: 48 KB). 0: no bound but each tree's own.
    std::int64_t tree_nodes_total = 768 * 1024;
    /// How many ticks before its clip's blend window an avatar may choose its next clip when
    /// many fall due together (CommitSchedule), and the fewest choices a tick may make before
    /// any is made early. An avatar alone always chooses in the tick before it is due.
    int commit_lead_ticks = 15;
    /// Tree nodes a tick may walk to take new threats, all avatars (MotionTree::threatWork); 0:
    /// with an adaptive budget what its model allows, else unbounded. A tree left out neither
    /// takes them nor grows until its turn; one that chooses its clip in the tick never waits.
    std::int64_t threat_nodes_per_tick = 0;
    /// Whatever the allowance, at least one in this many of the trees whose threats wait goes
    /// each tick, those that waited longest first: a tree waits about this many ticks at most
    /// (a crowd under a rocket each otherwise waited seconds, one tree a tick, and stood still
    /// as rockets hit). 0: the allowance alone.
    int threat_max_wait_ticks = 6;
    int min_commits_per_tick = 8;
    /// With avoid_avatars: a tree checks its nodes again against the neighbours that committed
    /// new motion in one plan phase of this many, trees in turn (agent index + tick), taking
    /// every commit since its last turn. A crowd that commits in step (avatars held by their
    /// neighbours stand together) had every tree re-check in the same tick, every half second.
    /// A tree's own choice always checks every node against every neighbour first, so a later
    /// re-check changes what it grows next, never what it plays. 1: every tree every tick.
    int avatar_recheck_ticks = 4;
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
    /// Count, each tick, the avatars whose played frame has a part box overlapping another
    /// avatar's (AvatarOverlaps; ground truth of interpenetration).
    bool count_overlaps = true;
    /// Keep every clip each avatar starts, in order (AvatarStats::clip_sequence: what tests
    /// and the planner benchmark compare). A room that runs for days turns it off: it grows by
    /// one entry an avatar per commit.
    bool record_clip_sequence = true;
    /// With planner.avoid_avatars: of two avatars held up face to face, steered against each
    /// other, the one of the higher handle index gives way for a while (Simulation::giveWay),
    /// so that neither waits on the other for ever.
    bool give_way = true;
    /// Planner worker threads besides the tick's own (0: plan on the tick's thread).
    std::size_t planner_threads = 0;
};

}  // namespace feint::sim
