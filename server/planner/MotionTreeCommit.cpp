// Committing a motion tree: choosing the next clip, freeing what was not chosen and re-rooting
// the tree on it.

#include "planner/MotionTree.h"

#include <algorithm>

namespace feint::planner {

motion::MotionSegment MotionTree::commit() {
    ++m_version;
    if (m_pool[m_root].first_child == kNoNode) {
        // An empty tree at commit time (no budget yet, or a fresh reset): expand the root now,
        // beyond the budget, so the avatar always has a next clip.
        ++m_counters.forced_expansions;
        m_pool[m_root].flags &= static_cast<std::uint8_t>(~TreeNode::kCollided);
        // Beyond the budget: the clips as recorded only (a starved crowd would otherwise pay
        // for every warp of every next clip); the root widens in its turn if budget comes.
        expand(m_root, 0, true);
        trackRocketsNowInReach();
    }
    // Every node was checked against the neighbours when it was made, up to the horizon as it
    // was then: its frames since come within it (and a neighbour's held pose may have become
    // motion), so every node starting within the horizon is checked again against the
    // neighbours as they are now, at any depth: a clip that can only go on (a walk's pieces)
    // may lead a few clips on into a neighbour with no way out, and only the whole chain shows it.
    recheckNodes(nullptr);
    // A root with one child (a piece whose clip only goes on) has nothing to choose: no
    // analysis. Else the analysis picks.
    const NodeIndex first = m_pool[m_root].first_child;
    NodeIndex chosen = first;
    if (m_pool[first].next_sibling != kNoNode) {
        const TreeChoice choice = chooseChild();
        m_counters.analysed_nodes += choice.analysed;
        chosen = choice.child;
    } else {
        ++m_counters.single_child_commits;
    }
    if (m_pool[chosen].dead()) {
        ++m_counters.all_collided_commits;
    }
    const std::size_t before = m_pool.used();
    // Free every node outside the chosen subtree (the old root and the other subtrees) and
    // make times and depths relative to the new root, in one pass over the pool in slot order
    // rather than walks through the tree's links: a node is kept when its parent is, each
    // node's answer found once, walking up to the nearest node that has one.
    constexpr std::uint8_t kUnknown = 0;
    constexpr std::uint8_t kKeep = 1;
    constexpr std::uint8_t kFree = 2;
    const std::size_t size = m_pool.highWater();
    std::vector<std::uint8_t> fate(size, kUnknown);
    fate[static_cast<std::size_t>(chosen)] = kKeep;
    fate[static_cast<std::size_t>(m_root)] = kFree;
    const float delta = m_pool[chosen].t_rel_s;
    std::int64_t max_depth = 0;
    for (std::size_t i = 0; i < size; ++i) {
        TreeNode& n = m_pool[static_cast<NodeIndex>(i)];
        if ((n.flags & TreeNode::kInUse) == 0) {
            continue;
        }
        m_stack.clear();
        NodeIndex j = static_cast<NodeIndex>(i);
        while (fate[static_cast<std::size_t>(j)] == kUnknown) {
            m_stack.push_back(j);
            j = m_pool[j].parent;
        }
        const std::uint8_t f = fate[static_cast<std::size_t>(j)];
        for (const NodeIndex k : m_stack) {
            fate[static_cast<std::size_t>(k)] = f;
        }
        if (f == kKeep) {
            n.t_rel_s -= delta;
            n.depth = static_cast<std::uint16_t>(n.depth - 1);
            max_depth = std::max<std::int64_t>(max_depth, n.depth);
        } else {
            m_pool.release(static_cast<NodeIndex>(i));
            ++m_counters.freed_nodes;
        }
    }
    TreeNode& root = m_pool[chosen];
    m_root_time_s += delta;
    m_root = chosen;
    m_origin = endPosition(motion::PlacementTransform(root.placement), root.clip);
    root.parent = kNoNode;
    root.next_sibling = kNoNode;
    // It plays regardless: as the root it may grow again.
    root.flags &= static_cast<std::uint8_t>(~(TreeNode::kCollided | TreeNode::kDoomed));
    root.t_rel_s = 0.0f;
    root.own_hits = 0;
    root.path_hits = 0;
    root.m_path = 1.0f;
    root.min_avoid = 1.0f;
    ++m_counters.commits;
    m_counters.last_remaining = static_cast<std::int64_t>(m_pool.used());
    m_counters.last_deleted = static_cast<std::int64_t>(before - m_pool.used());
    m_counters.last_depth = max_depth;
    m_counters.last_expansions = m_counters.expansions_since_commit;
    m_counters.expansions_since_commit = 0;
    rescoreAll();
    return playing();
}

}  // namespace feint::planner
