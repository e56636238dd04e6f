#pragma once

#include <cstdint>

namespace feint::planner {

/// What a tree did, for the lab, the metrics and the debug overlay.
struct TreeCounters {
    std::int64_t expansions_total = 0;  ///< every expansion since reset
    std::int64_t expansions_since_commit = 0;
    std::int64_t commits = 0;
    std::int64_t pool_full = 0;             ///< expansions refused because the pool was full
    std::int64_t forced_expansions = 0;     ///< commits that found an empty tree
    std::int64_t all_collided_commits = 0;  ///< commits where every root child collided
    std::int64_t rescores = 0;
    std::int64_t rescored_nodes = 0;        ///< nodes scored again by re-scores, summed
    std::int64_t analysed_nodes = 0;        ///< nodes the commit analysis visited, summed
    std::int64_t single_child_commits = 0;  ///< commits with one root child: no analysis
    std::int64_t freed_nodes = 0;           ///< nodes freed by commits and prunes, summed
    std::int64_t command_prunes = 0;        ///< command changes that cut a full tree back
    std::int64_t full_prunes = 0;           ///< full pools cut back to the root's children
    std::int64_t widened_nodes = 0;         ///< expansions into a node's warped successors
    std::int64_t loops_broken = 0;          ///< loops between two opposite clips broken
    std::int64_t avatar_rechecks = 0;       ///< nodes checked again after neighbours' commits
    std::int64_t avatar_contacts = 0;       ///< of them, found to meet a neighbour now
    /// Root children refused at commit: their way to rest met a neighbour's reservation.
    std::int64_t reserve_refusals = 0;
    /// Commits that took the first clip of the root's way to rest, nothing else being clear.
    std::int64_t reserve_stops = 0;
    std::int64_t rockets_out_of_reach = 0;  ///< rockets left out by reach, summed over calls
    std::int64_t rockets_evicted = 0;       ///< tracked rockets given up for nearer ones
    std::int64_t rockets_passed_over = 0;   ///< within reach, farther than all 32 tracked
    std::int64_t rockets_tracked = 0;       ///< rockets given a slot, summed
    std::int64_t rocket_checked_nodes = 0;  ///< nodes checked against those rockets, summed
    std::int64_t threat_looks = 0;  ///< times the live rockets were matched against the slots
    // At the last commit:
    std::int64_t last_remaining = 0;   ///< nodes kept under the new root
    std::int64_t last_deleted = 0;     ///< nodes freed with the other subtrees
    std::int64_t last_depth = 0;       ///< depth of the kept tree
    std::int64_t last_expansions = 0;  ///< expansions between the previous commit and this one
};

}  // namespace feint::planner
