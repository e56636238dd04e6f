#include "net/TreeMessage.h"

#include <cmath>
#include <map>
#include <vector>

namespace feint::net {

protocol::TreeDebug treeMessage(const planner::MotionTree& tree, protocol::AvatarId avatar,
                                int max_nodes, std::int64_t now_ms, std::int64_t budget_nodes) {
    const planner::NodePool& pool = tree.pool();
    protocol::TreeDebug t;
    t.time_ms = now_ms;
    t.avatar = avatar;
    t.total_nodes = static_cast<int>(tree.nodeCount());
    // Breadth-first from the root, so the cap keeps the nearest future.
    std::map<planner::NodeIndex, int> index_of;
    std::vector<planner::NodeIndex> queue{tree.root()};
    for (std::size_t q = 0; q < queue.size() && static_cast<int>(t.nodes.size()) < max_nodes; ++q) {
        const planner::NodeIndex i = queue[q];
        const planner::TreeNode& n = pool[i];
        protocol::TreeNode out;
        out.parent =
            n.parent == planner::kNoNode || index_of.count(n.parent) == 0 ? -1 : index_of[n.parent];
        out.clip = n.clip;
        out.position_m = n.placement.position;
        out.start_offset_ms =
            static_cast<int>(std::llround((tree.rootTime() + n.t_rel_s) * 1000.0) - now_ms);
        out.priority = n.priority;
        out.dead = n.dead();
        index_of[i] = static_cast<int>(t.nodes.size());
        t.nodes.push_back(out);
        for (planner::NodeIndex c = n.first_child; c != planner::kNoNode;
             c = pool[c].next_sibling) {
            queue.push_back(c);
        }
    }
    const planner::TreeCounters& k = tree.counters();
    t.last_remaining = k.last_remaining;
    t.last_deleted = k.last_deleted;
    t.last_expansions = k.last_expansions;
    t.expansions_since_commit = k.expansions_since_commit;
    t.budget_nodes = budget_nodes;
    t.best_path.push_back(0);
    for (planner::NodeIndex i : tree.bestPath()) {
        auto it = index_of.find(i);
        if (it == index_of.end()) {
            break;
        }
        t.best_path.push_back(it->second);
    }
    return t;
}

}  // namespace feint::net
