#pragma once

#include "planner/MotionTree.h"
#include "protocol/ServerMessages.h"

#include <cstdint>

namespace feint::net {

/// One avatar's motion tree as the debug overlay's `tree` message (protocol/README.md, "Debug
/// tree node tuples"): breadth-first from the root, `max_nodes` at most, so a capped tree keeps
/// the nearest future whole; the best path as far as the nodes sent reach; the tree's counters
/// and the avatar's node budget this tick.
protocol::TreeDebug treeMessage(const planner::MotionTree& tree, protocol::AvatarId avatar,
                                int max_nodes, std::int64_t now_ms, std::int64_t budget_nodes);

}  // namespace feint::net
