#pragma once

#include "lab/Statistics.h"

#include <cstdint>
#include <map>
#include <vector>

namespace feint::lab {

/// What one run of one point measured; tallies of a point's repeats are merged in repeat order.
struct RunTally {
    // Rockets (random_rockets, shooter).
    std::int64_t launched = 0;
    std::int64_t hits = 0;           ///< ended on the avatar
    std::int64_t exploded = 0;       ///< ended on an obstacle
    std::int64_t expired = 0;        ///< outlived their lifetime: dodged
    std::int64_t blocked_shots = 0;  ///< shooter: no clear line of fire
    // Trees (every kind).
    SampleSums remaining;  ///< nodes kept under the new root at each commit
    std::int64_t commits = 0;
    std::int64_t expansions = 0;
    double plan_s = 0.0;  ///< wall clock spent in the plan phase (seconds)
    double sim_s = 0.0;   ///< simulated seconds
    // Avatar (scenes, maze).
    std::int64_t runs = 0;
    std::int64_t passed = 0;           ///< runs that got past the obstacle / reached the goal
    std::int64_t collision_ticks = 0;  ///< ticks whose played frame overlapped an obstacle
    SampleSums beyond_m;               ///< scenes: how far past the obstacles' far edge (metres)
    SampleSums time_to_pass_s;         ///< runs that passed: when (seconds)
    std::map<int, std::int64_t> clips_used;  ///< clip id -> commits
    std::int64_t warped_clips = 0;           ///< of those, started as a warped variant
    // One run's end (not merged): its ticks and the world's hash then (a run record's end).
    std::int64_t ticks = 0;
    std::uint64_t world_hash = 0;
    // A pilot's new directions (response): seconds from each command to the first frame of a
    // clip that serves it, in the order given.
    std::vector<double> reversal_s;  ///< the direction reversed
    std::vector<double> turn_s;      ///< a quarter turn
    // Avatars among avatars (crossing).
    std::int64_t overlap_ticks = 0;  ///< avatar-ticks with a part inside another avatar
    double avatar_s = 0.0;           ///< avatars times simulated seconds
    std::int64_t crossings = 0;      ///< ends of their walks reached (sim::CrossingGroups)

    /// Rockets that ended (hit, exploded or expired); still flying at the end do not count.
    std::int64_t ended() const { return hits + exploded + expired; }
    /// Adds another run's counts.
    void merge(const RunTally& other);
};

}  // namespace feint::lab
