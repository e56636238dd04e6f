// Committing a motion tree: choosing the next clip, freeing what was not chosen and re-rooting
// the tree on it.

#include "planner/MotionTree.h"

#include "motion/StopPaths.h"
#include "world/AvatarForecast.h"
#include "world/AvatarGrid.h"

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
    if (m_reserve) {
        chosen = clearOfReservations(chosen);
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

NodeIndex MotionTree::clearOfReservations(NodeIndex chosen) {
    const world::AvatarForecast& forecast = *m_context.forecast;
    const world::AvatarGrid& grid = *m_context.avatars;
    const motion::StopPaths& stops = *m_context.stops;
    const motion::MotionLibrary& lib = *m_context.library;
    const std::optional<std::size_t> self = forecast.indexOf(m_self, m_self_hint);
    if (forecast.size() == 0 || grid.size() != forecast.size()) {
        return chosen;  // no neighbours this tick
    }
    m_self_hint = self.value_or(0);
    const std::size_t me = self.value_or(forecast.size());
    // Each root child found to meet a reservation is marked collided, so that the analysis
    // chooses among the others; the first clear one is taken.
    while (!m_pool[chosen].dead()) {
        TreeNode& n = m_pool[chosen];
        m_reserve_motion.clear();
        m_reserve_motion.push_back({n.clip, m_root_time_s + n.t_rel_s, n.placement});
        world::AvatarForecast::appendWayToRest(
            lib, stops, m_reserve_motion, forecast.time() + world::AvatarForecast::kMaxWindowS);
        const std::optional<double> contact = forecast.firstContact(grid, me, m_reserve_motion);
        if (!contact) {
            return chosen;
        }
        ++m_counters.reserve_refusals;
        n.flags |= TreeNode::kCollided;
        const double into_s = *contact - (m_root_time_s + n.t_rel_s);
        n.collision_frame = static_cast<std::uint8_t>(std::clamp(
            static_cast<int>(into_s * lib.fps()), 0, std::min(255, lib.clip(n.clip).frameCount())));
        n.priority = 0.0f;
        chosen = chooseChild().child;
    }
    // Nothing is clear: the root's own way to rest is, as every neighbour's commit kept clear
    // of it (only a clip the simulation forced, or avatars placed inside one another, break
    // that).
    const int stop = stops.next(m_pool[m_root].clip);
    for (NodeIndex c = m_pool[m_root].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        if (m_pool[c].clip == stop) {
            ++m_counters.reserve_stops;
            return c;
        }
    }
    return chosen;
}

}  // namespace feint::planner
