// The commit analysis of a motion tree (thesis Figure 6.6 and the dodging leaf choice): which
// root child to commit, from values found for every node, and the path it favours.

#include "planner/MotionTree.h"

#include "motion/MotionLibrary.h"
#include "planner/Popcount.h"

#include <algorithm>
#include <limits>

namespace feint::planner {

void MotionTree::evaluate(TreeChoice& out) const {
    constexpr float kNone = -std::numeric_limits<float>::infinity();
    const std::size_t size = m_pool.highWater();
    out.value.assign(size, 0.0f);
    out.health.assign(size, kNone);
    out.avoid.assign(size, kNone);
    // Children before parents, without chasing the tree's links through cold memory: one pass
    // over the pool in slot order (every node in use is in the tree) copies what the analysis
    // needs into small arrays and sorts the nodes by depth; the deepest are then done first,
    // each handing its values to its parent. The maxima taken are the same in any order.
    struct Own {
        NodeIndex parent;
        float priority;
        float leaf_health;  // health at the common horizon, were it a leaf (kNone: not yet known)
        float min_avoid;
        std::uint16_t depth;
        bool live;
    };
    std::vector<Own> own(size);
    std::vector<std::size_t> per_depth;
    TransformCache transforms;  // sibling leaves lie side by side and share a start
    // Health at the common horizon: the leaf's own prediction, less the rockets that would
    // still hit it if the avatar held the leaf's last pose afterwards.
    const auto leafHealth = [&](const TreeNode& n) {
        return n.health -
               m_settings.damage_per_hit * static_cast<float>(popcount(tailHits(n, transforms)));
    };
    for (std::size_t i = 0; i < size; ++i) {
        const TreeNode& n = m_pool[static_cast<NodeIndex>(i)];
        if ((n.flags & TreeNode::kInUse) == 0) {
            continue;
        }
        const bool live = !n.dead();
        own[i] = {n.parent,    n.priority, live && n.first_child == kNoNode ? leafHealth(n) : kNone,
                  n.min_avoid, n.depth,    live};
        if (per_depth.size() <= n.depth) {
            per_depth.resize(n.depth + 1u, 0);
        }
        ++per_depth[n.depth];
    }
    // Slots by depth, deepest first (a counting sort).
    std::vector<std::size_t> start(per_depth.size() + 1, 0);
    for (std::size_t d = per_depth.size(); d-- > 0;) {
        start[d] = start[d + 1] + per_depth[d];
    }
    const std::size_t used = start[0];
    std::vector<NodeIndex> order(used);
    std::vector<std::size_t> next(per_depth.size());
    for (std::size_t d = 0; d < per_depth.size(); ++d) {
        next[d] = start[d + 1];
    }
    for (std::size_t i = 0; i < size; ++i) {
        if ((m_pool[static_cast<NodeIndex>(i)].flags & TreeNode::kInUse) != 0) {
            order[next[own[i].depth]++] = static_cast<NodeIndex>(i);
        }
    }
    // Each node's best child so far: Figure 6.6's value (a path may end at any node: a child
    // worth less than 0 is not taken), and, dodging, the best leaf below by health, then by the
    // path's minimum avoid rate.
    std::vector<float> best_value(size, 0.0f);
    std::vector<float> best_health(size, kNone);
    std::vector<float> best_avoid(size, kNone);
    for (const NodeIndex i : order) {
        const std::size_t k = static_cast<std::size_t>(i);
        const Own& o = own[k];
        if (!o.live) {
            out.value[k] = 0.0f;  // health and avoid stay kNone
        } else {
            out.value[k] = o.priority + best_value[k];
            if (best_health[k] == kNone) {  // a leaf: no live child
                out.health[k] = o.leaf_health != kNone ? o.leaf_health : leafHealth(m_pool[i]);
                out.avoid[k] = o.min_avoid;
            } else {
                out.health[k] = best_health[k];
                out.avoid[k] = best_avoid[k];
            }
        }
        if (o.parent == kNoNode) {
            continue;
        }
        const std::size_t p = static_cast<std::size_t>(o.parent);
        best_value[p] = std::max(best_value[p], out.value[k]);
        if (out.health[k] > best_health[p] ||
            (out.health[k] == best_health[p] && out.avoid[k] > best_avoid[p])) {
            best_health[p] = out.health[k];
            best_avoid[p] = out.avoid[k];
        }
    }
    out.analysed = static_cast<std::int64_t>(used);
}

TreeChoice MotionTree::chooseChild() const {
    TreeChoice choice;
    const TreeNode& root = m_pool[m_root];
    if (root.first_child == kNoNode) {
        return choice;
    }
    // Every child is dead: the least bad is a doomed one (it collides only later), else the one
    // that collides latest (then the simplest).
    bool all_collided = true;
    for (NodeIndex c = root.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        all_collided = all_collided && m_pool[c].dead();
    }
    const motion::MotionLibrary& lib = *m_context.library;
    if (all_collided) {
        NodeIndex best = root.first_child;
        for (NodeIndex c = root.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            const TreeNode& n = m_pool[c];
            const TreeNode& b = m_pool[best];
            const int nf = n.doomed() ? 1000 : n.collision_frame;
            const int bf = b.doomed() ? 1000 : b.collision_frame;
            if (nf > bf ||
                (nf == bf && lib.clip(n.clip).preference > lib.clip(b.clip).preference)) {
                best = c;
            }
        }
        choice.child = best;
        return choice;
    }
    evaluate(choice);
    const bool dodge = dodging();
    NodeIndex best = kNoNode;
    float best_a = 0.0f;
    float best_b = 0.0f;
    float best_latency = 0.0f;
    for (NodeIndex c = root.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        const TreeNode& n = m_pool[c];
        if (n.dead()) {
            continue;
        }
        float a = 0.0f;
        float b = 0.0f;
        switch (m_settings.analysis) {
            case Analysis::BestPath:
                a = dodge ? choice.health[static_cast<std::size_t>(c)]
                          : choice.value[static_cast<std::size_t>(c)];
                b = dodge ? choice.avoid[static_cast<std::size_t>(c)] : 0.0f;

                break;
            case Analysis::BestSubtree: {
                // Mean leaf health, then mean avoid rate of all nodes (command: mean priority).
                double leaf_health = 0.0;
                double avoid = 0.0;
                double priority = 0.0;
                int leaves = 0;
                int nodes = 0;
                std::vector<NodeIndex> stack{c};
                while (!stack.empty()) {
                    const NodeIndex i = stack.back();
                    stack.pop_back();
                    const TreeNode& x = m_pool[i];
                    if (x.dead()) {
                        continue;
                    }
                    ++nodes;
                    avoid += x.avoid;
                    priority += std::max(0.0f, x.priority);
                    bool leaf = true;
                    for (NodeIndex y = x.first_child; y != kNoNode; y = m_pool[y].next_sibling) {
                        if (!m_pool[y].dead()) {
                            leaf = false;
                        }
                        stack.push_back(y);
                    }
                    if (leaf) {
                        ++leaves;
                        leaf_health += x.health;
                    }
                }
                a = dodge ? static_cast<float>(leaf_health / leaves)
                          : static_cast<float>(priority / nodes);
                b = dodge ? static_cast<float>(avoid / nodes) : 0.0f;
                break;
            }
            case Analysis::RootChildren:
                a = dodge ? n.health : n.priority;
                b = dodge ? n.avoid : 0.0f;
                break;
        }
        // Dodging, between equally healthy children the one that commits the avatar for the
        // shorter time wins (reaction latency: a rocket launched while a clip plays can only
        // change what follows it), then the higher avoid rate.
        const float latency = dodge && m_settings.prefer_short_clips_when_dodging
                                  ? static_cast<float>(lib.advanceSeconds(n.clip))
                                  : 0.0f;
        if (best == kNoNode || a > best_a ||
            (a == best_a && (latency < best_latency || (latency == best_latency && b > best_b)))) {
            best = c;
            best_a = a;
            best_b = b;
            best_latency = latency;
        }
    }
    choice.child = best;
    return choice;
}

std::vector<NodeIndex> MotionTree::bestPath() const {
    const TreeChoice choice = chooseChild();
    std::vector<NodeIndex> path;
    NodeIndex c = choice.child;
    const bool dodge = dodging();
    while (c != kNoNode) {
        path.push_back(c);
        NodeIndex next = kNoNode;
        for (NodeIndex y = m_pool[c].first_child; y != kNoNode; y = m_pool[y].next_sibling) {
            const std::size_t yk = static_cast<std::size_t>(y);
            if (m_pool[y].dead()) {
                continue;
            }
            if (next == kNoNode) {
                next = y;
                continue;
            }
            const std::size_t nk = static_cast<std::size_t>(next);
            const bool better = dodge ? (choice.health[yk] > choice.health[nk] ||
                                         (choice.health[yk] == choice.health[nk] &&
                                          choice.avoid[yk] > choice.avoid[nk]))
                                      : choice.value[yk] > choice.value[nk];
            if (better) {
                next = y;
            }
        }
        c = next;
    }
    return path;
}

}  // namespace feint::planner
