#pragma once

#include <cstdint>

namespace feint::sim {

/// Where one tick's time went, phase by phase (seconds of wall clock), and what it did.
struct TickProfile {
    double inputs_s = 0.0;
    double world_s = 0.0;
    double plan_s = 0.0;
    double publish_s = 0.0;
    std::int64_t expansions = 0;     ///< node expansions in the plan phase, all avatars
    std::int64_t commits = 0;        ///< segments committed in the world phase
    std::int64_t overlap_ticks = 0;  ///< avatars whose played frame overlapped another's
    std::int64_t loops = 0;  ///< avatars caught looping between two opposite clips (DitherWatch)
    std::int64_t warped_clips = 0;            ///< clips started as a warps graph's variant
    std::int64_t late_commits = 0;            ///< of them, chosen on the tick thread (no plan phase
                                              ///< had prepared them: a just-added avatar)
    std::int64_t prepared_commits = 0;        ///< avatars that chose their next clip (plan phase)
    std::int64_t commit_visits_expected = 0;  ///< nodes those choices were to visit (2 a node)
    double threat_nodes = 0.0;          ///< tree nodes the threats' work that waited took this tick
    std::int64_t threat_trees = 0;      ///< trees whose threats' work waited its turn and took it
    std::int64_t threats_deferred = 0;  ///< trees whose threats' work waited for a later tick
    /// Trees whose turn it was to check their nodes again against neighbours' new commits
    /// (PlanBudgetSettings::avatar_recheck_ticks), and some had come.
    std::int64_t recheck_trees = 0;
    /// Clips a tree chose that met a reservation chosen in the same tick by an avatar checked
    /// before it, replaced by its way to rest (PlannerSettings::avoid_avatars_reserve).
    std::int64_t reserve_overrides = 0;
    std::int64_t rescored_nodes = 0;  ///< nodes re-scored (plan phase), all trees
    /// Nodes the trees' pools hold, all trees: their high-water marks, which their memory
    /// follows (64 bytes a node; bounded by PlanBudgetSettings::tree_nodes_total).
    std::int64_t tree_nodes_held = 0;
    std::int64_t analysed_nodes = 0;  ///< nodes the commit analyses visited, all trees
    std::int64_t freed_nodes = 0;     ///< nodes freed by commits, all trees
    /// Tree nodes visited on the tick thread (late commits): 0 when every commit was prepared.
    std::int64_t tick_thread_nodes = 0;
    std::int64_t nodes_per_avatar = 0;  ///< the node budget each avatar had (node budgets per
                                        ///< tick; 0 with nodes_per_second)
    double budget_scale = 1.0;          ///< the adaptive budget's factor this tick (1: full budget)

    double total_s() const { return inputs_s + world_s + plan_s + publish_s; }
};

}  // namespace feint::sim
