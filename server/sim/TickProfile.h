#pragma once

#include <cstdint>

namespace feint::sim {

/// Where one tick's time went, phase by phase (seconds of wall clock), and what it did.
struct TickProfile {
    double inputs_s = 0.0;
    double world_s = 0.0;
    double plan_s = 0.0;
    double publish_s = 0.0;
    std::int64_t expansions = 0;        ///< node expansions in the plan phase, all avatars
    std::int64_t commits = 0;           ///< segments committed in the world phase
    std::int64_t nodes_per_avatar = 0;  ///< the node budget each avatar had (node budgets per
                                        ///< tick; 0 with nodes_per_second)
    double budget_scale = 1.0;          ///< the adaptive budget's factor this tick (1: full budget)

    double total_s() const { return inputs_s + world_s + plan_s + publish_s; }
};

}  // namespace feint::sim
