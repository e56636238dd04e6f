#include "planner/MotionTree.h"

#include "motion/MotionLibrary.h"
#include "planner/PriorityTerms.h"
#include "world/AvatarCollision.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"
#include "world/SegmentHitsBox.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>

namespace feint::planner {
namespace {

template <typename Entry>
bool heapLess(const Entry& a, const Entry& b) {
    // Highest priority on top; among equals the oldest (lowest sequence) first.
    if (a.priority != b.priority) {
        return a.priority < b.priority;
    }
    return a.sequence > b.sequence;
}

int popcount(std::uint32_t v) {
    return static_cast<int>(std::bitset<32>(v).count());
}

}  // namespace

MotionTree::MotionTree(const PlannerContext& context, const PlannerSettings& settings)
    : m_context(context),
      m_settings(settings),
      m_pool(static_cast<std::size_t>(std::max(settings.node_capacity, 16))) {
    m_score_value.resize(m_pool.capacity());
    m_score_health.resize(m_pool.capacity());
    m_score_avoid.resize(m_pool.capacity());
    // The margin (see reachMarginM()): a node's frames stay within the farthest ground point
    // of its clip from its start, and its parts within the clip's bound around it.
    const motion::MotionLibrary& lib = *context.library;
    float step = 0.0f;
    float body = 0.0f;
    for (int id = 1; id <= static_cast<int>(lib.clips().size()); ++id) {
        const motion::Clip& clip = lib.clip(id);
        for (const motion::Placement& g : clip.ground) {
            step = std::max(step, glm::length(g.position));
        }
        const motion::Aabb b = context.volumes->clipBound(id, {}, 0, clip.frameCount());
        body = std::max({body, -b.min.x, b.max.x, -b.min.z, b.max.z});
    }
    m_margin_m = step + body + settings.alert_range_m;
}

void MotionTree::includeStart(const glm::vec2& position) {
    m_starts_min = glm::min(m_starts_min, position);
    m_starts_max = glm::max(m_starts_max, position);
}

bool MotionTree::withinReach(const RocketThreat& rocket) const {
    if (!m_settings.filter_threats_by_reach) {
        return true;
    }
    // The whole flight from launch, as the avoid rate (Figure 6.18) measures it, against the
    // box of node starts grown by the margin (a square: a superset of the round reach).
    const glm::vec3 end = rocket.positionAt(rocket.end_time_s);
    constexpr float kTall = 1e6f;
    const motion::Aabb box{{m_starts_min.x - m_margin_m, -kTall, m_starts_min.y - m_margin_m},
                           {m_starts_max.x + m_margin_m, kTall, m_starts_max.y + m_margin_m}};
    return world::segmentHitsBox(rocket.origin, end, box).has_value();
}

void MotionTree::reset(const motion::MotionSegment& playing, float health) {
    m_pool.clear();
    m_frontier.clear();
    for (RocketSlot& slot : m_rockets) {
        slot.active = false;
    }
    m_root = m_pool.allocate();
    TreeNode& root = m_pool[m_root];
    root.clip = static_cast<std::uint16_t>(playing.clip);
    root.placement = playing.placement;
    root.health = health;
    m_root_time_s = playing.start_time_s;
    m_root_health = health;
    m_starts_min = m_starts_max = playing.placement.position;
    m_out_of_reach.clear();
    m_counters = TreeCounters{};
    m_cameras.clear();
    updateDodging();
    pushFrontier(m_root);
}

motion::MotionSegment MotionTree::playing() const {
    const TreeNode& root = m_pool[m_root];
    return {root.clip, m_root_time_s, root.placement};
}

double MotionTree::commitTime() const {
    return m_root_time_s + m_context.library->advanceSeconds(m_pool[m_root].clip);
}

bool MotionTree::dodging() const {
    return m_dodging;
}

void MotionTree::updateDodging() {
    m_dodging = !m_cameras.empty() || std::any_of(m_rockets.begin(), m_rockets.end(),
                                                  [](const RocketSlot& s) { return s.active; });
}

bool MotionTree::expandable(const TreeNode& n) const {
    const float horizon = dodging() ? m_settings.horizon_s : m_settings.command_horizon_s;
    return (n.flags & TreeNode::kInUse) != 0 && !n.dead() && !n.expanded() &&
           (m_settings.max_depth == 0 || n.depth < m_settings.max_depth) &&
           (horizon <= 0.0f || n.t_rel_s < horizon);
}

void MotionTree::setCommand(std::optional<glm::vec2> direction) {
    if (direction && glm::length(*direction) > 0.0f) {
        direction = glm::normalize(*direction);
    } else {
        direction.reset();
    }
    const bool same = direction.has_value() == m_command.has_value() &&
                      (!direction || glm::distance(*direction, *m_command) < 1e-4f);
    if (same) {
        return;
    }
    const bool changed = m_command.has_value() || direction.has_value();
    m_command = direction;
    // A tree grown for another direction is mostly useless for this one, and a full pool would
    // leave no room to explore the new one: when over half full, keep only the root's children.
    if (changed && m_pool.used() * 2 > m_pool.capacity()) {
        pruneBelowRootChildren();
    }
    rescoreAll();
}

void MotionTree::pruneBelowRootChildren() {
    for (NodeIndex c = m_pool[m_root].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        TreeNode& child = m_pool[c];
        NodeIndex g = child.first_child;
        while (g != kNoNode) {
            const NodeIndex next = m_pool[g].next_sibling;
            freeSubtree(g);
            g = next;
        }
        child.first_child = kNoNode;
        child.flags &= static_cast<std::uint8_t>(~(TreeNode::kExpanded | TreeNode::kDoomed));
    }
    ++m_counters.command_prunes;
}

void MotionTree::setHealth(float health) {
    if (health == m_root_health) {
        return;
    }
    m_root_health = health;
    rescoreAll();
}

void MotionTree::setThreats(const Threats& threats) {
    bool changed = false;
    // Rockets that ended: free their slots (their bits are cleared by the re-score).
    for (RocketSlot& slot : m_rockets) {
        if (!slot.active) {
            continue;
        }
        const bool alive =
            std::any_of(threats.rockets.begin(), threats.rockets.end(),
                        [&](const RocketThreat& r) { return r.id == slot.rocket.id; });
        if (!alive) {
            slot.active = false;
            changed = true;
        }
    }
    // New rockets within reach: take a slot and check every node against them.
    m_out_of_reach.clear();
    for (const RocketThreat& rocket : threats.rockets) {
        const bool known =
            std::any_of(m_rockets.begin(), m_rockets.end(),
                        [&](const RocketSlot& s) { return s.active && s.rocket.id == rocket.id; });
        if (known) {
            continue;
        }
        if (!withinReach(rocket)) {
            ++m_counters.rockets_out_of_reach;
            m_out_of_reach.push_back(rocket);
            continue;
        }
        changed = trackRocket(rocket) || changed;
    }
    // Cameras move every tick; re-score only when one moved noticeably.
    bool cameras_same = threats.cameras.size() == m_cameras.size();
    for (std::size_t i = 0; cameras_same && i < m_cameras.size(); ++i) {
        cameras_same = glm::distance(threats.cameras[i].position, m_cameras[i].position) < 0.05f &&
                       glm::distance(glm::normalize(threats.cameras[i].view),
                                     glm::normalize(m_cameras[i].view)) < 0.01f;
    }
    if (!cameras_same) {
        m_cameras = threats.cameras;
        changed = true;
    }
    updateDodging();
    if (changed) {
        rescoreAll();
    }
}

bool MotionTree::trackRocket(const RocketThreat& rocket) {
    auto free_slot = std::find_if(m_rockets.begin(), m_rockets.end(),
                                  [](const RocketSlot& s) { return !s.active; });
    if (free_slot == m_rockets.end()) {
        return false;  // more live rockets than slots: the nearest 32 are enough to dodge
    }
    free_slot->active = true;
    free_slot->rocket = rocket;
    free_slot->end = rocket.positionAt(rocket.end_time_s);
    const std::uint32_t bit = 1u << static_cast<unsigned>(free_slot - m_rockets.begin());
    m_stack.clear();
    for (NodeIndex c = m_pool[m_root].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        m_stack.push_back(c);
    }
    while (!m_stack.empty()) {
        const NodeIndex i = m_stack.back();
        m_stack.pop_back();
        TreeNode& n = m_pool[i];
        if (!n.dead()) {
            n.own_hits |= predictHits(n.clip, n.placement, m_root_time_s + n.t_rel_s, bit);
        }
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            m_stack.push_back(c);
        }
    }
    return true;
}

std::uint32_t MotionTree::predictHits(int clip, const motion::Placement& placement, double start_s,
                                      std::uint32_t slots) const {
    const motion::MotionLibrary& lib = *m_context.library;
    const world::ClipVolumes& volumes = *m_context.volumes;
    const int frames = lib.clip(clip).frameCount();
    const double dt = 1.0 / lib.fps();
    const double end_s = start_s + (frames - 1) * dt;
    std::uint32_t hits = 0;
    motion::PartBoxes boxes{};
    bool have_bound = false;
    motion::Aabb bound{};
    for (int slot = 0; slot < kMaxRocketSlots; ++slot) {
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        const RocketSlot& rs = m_rockets[static_cast<std::size_t>(slot)];
        if ((slots & bit) == 0 || !rs.active) {
            continue;
        }
        const RocketThreat& r = rs.rocket;
        const double a = std::max(start_s, r.launch_time_s);
        const double b = std::min(end_s + dt, r.end_time_s);
        if (a > b) {
            continue;
        }
        if (!have_bound) {
            bound = volumes.clipBound(clip, placement, 0, frames);
            have_bound = true;
        }
        if (!world::segmentHitsBox(r.positionAt(a), r.positionAt(b), bound)) {
            continue;
        }
        // Frame f stands for [start + f dt, start + (f + 1) dt): sweep the rocket over it.
        const int first = std::max(0, static_cast<int>(std::floor((a - start_s) / dt)));
        const int last = std::min(frames - 1, static_cast<int>(std::floor((b - start_s) / dt)));
        for (int f = first; f <= last; ++f) {
            const double f0 = std::max(a, start_s + f * dt);
            const double f1 = std::min(b, start_s + (f + 1) * dt);
            const glm::vec3 p0 = r.positionAt(f0);
            const glm::vec3 p1 = r.positionAt(f1);
            if (!world::segmentHitsBox(p0, p1, volumes.frameBound(clip, f, placement))) {
                continue;
            }
            volumes.partBoxes(clip, f, placement, boxes);
            const bool hit = std::any_of(boxes.begin(), boxes.end(), [&](const motion::Aabb& box) {
                return world::segmentHitsBox(p0, p1, box).has_value();
            });
            if (hit) {
                hits |= bit;
                break;
            }
        }
    }
    return hits;
}

std::uint32_t MotionTree::tailHits(const TreeNode& n) const {
    if (!m_settings.common_horizon) {
        return 0;
    }
    const motion::MotionLibrary& lib = *m_context.library;
    const int frames = lib.clip(n.clip).frameCount();
    const double end_s = m_root_time_s + n.t_rel_s + (frames - 1) / static_cast<double>(lib.fps());
    std::uint32_t hits = 0;
    bool have_bound = false;
    motion::Aabb bound{};
    for (int slot = 0; slot < kMaxRocketSlots; ++slot) {
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        const RocketSlot& rs = m_rockets[static_cast<std::size_t>(slot)];
        if (!rs.active || (n.path_hits & bit) != 0) {
            continue;
        }
        const double a = std::max(end_s, rs.rocket.launch_time_s);
        const double b = rs.rocket.end_time_s;
        if (a >= b) {
            continue;
        }
        if (!have_bound) {
            bound = m_context.volumes->frameBound(n.clip, frames - 1, n.placement);
            have_bound = true;
        }
        if (world::segmentHitsBox(rs.rocket.positionAt(a), rs.rocket.positionAt(b), bound)) {
            hits |= bit;
        }
    }
    return hits;
}

void MotionTree::scoreNode(NodeIndex index) {
    const motion::MotionLibrary& lib = *m_context.library;
    TreeNode& n = m_pool[index];
    const TreeNode& p = m_pool[n.parent];
    const NodeIndex root = m_root;
    const bool parent_is_root = n.parent == root;
    const float parent_m_path = parent_is_root ? 1.0f : p.m_path;
    const float parent_min_avoid = parent_is_root ? 1.0f : p.min_avoid;
    const std::uint32_t parent_hits = parent_is_root ? 0u : p.path_hits;

    // Where this clip takes the avatar: its position for the terms below.
    const motion::Placement end = n.placement.compose(lib.successorPlacement(n.clip));
    const glm::vec3 pos3{end.position.x, m_settings.body_height_m, end.position.y};

    float avoid = 1.0f;
    for (const RocketSlot& slot : m_rockets) {
        if (slot.active) {
            avoid = std::min(avoid, rocketAvoidRate(slot.rocket.origin, slot.end, pos3,
                                                    m_settings.alert_range_m));
        }
    }
    for (const CameraThreat& camera : m_cameras) {
        avoid = std::min(
            avoid, userAvoidRate(camera.position, camera.view, pos3, m_settings.alert_range_m));
    }
    // Without a command the avatar is told to stay: a node that keeps it within still_radius
    // of the root scores 1, one that takes it away idle_match (the sideways value).
    const float position =
        m_command ? positionMatch(*m_command, m_pool[root].placement.position, end.position,
                                  m_settings.still_radius_m)
        : glm::distance(m_pool[root].placement.position, end.position) <= m_settings.still_radius_m
            ? 1.0f
            : m_settings.idle_match;
    const float mu = lib.clip(n.clip).preference;

    n.avoid = avoid;
    n.min_avoid = std::min(parent_min_avoid, avoid);
    n.path_hits = parent_hits | n.own_hits;
    n.health =
        m_root_health - m_settings.damage_per_hit * static_cast<float>(popcount(n.path_hits));
    // M_command (7.3 and 7.10 at once): a piloted avatar under fire is steered by both.
    n.m_path = parent_m_path * position * avoid * mu;

    if (n.dead()) {
        n.priority = 0.0f;
        return;
    }
    const Strategy strategy = dodging() ? m_settings.dodge_strategy : m_settings.command_strategy;
    float temporal = 1.0f;
    switch (strategy) {
        case Strategy::BreadthFirst:
            n.priority = -static_cast<float>(n.depth);
            return;
        case Strategy::GoalOnly:
            break;
        case Strategy::GoalAging:
        case Strategy::GoalDepthAging:
            temporal = agingFactor(m_settings.mu_aging, n.t_rel_s, 0.0);
            break;
        case Strategy::GoalDepth:
            temporal = depthFactor(m_settings.mu_depth, n.t_rel_s, 0.0);
            break;
    }
    n.priority = n.m_path * temporal * bloodFactor(m_settings.mu_blood, m_root_health, n.health);
}

void MotionTree::pushFrontier(NodeIndex index) {
    const TreeNode& n = m_pool[index];
    m_frontier.push_back({n.priority, m_sequence++, index, n.generation});
    std::push_heap(m_frontier.begin(), m_frontier.end(),
                   [](const FrontierEntry& a, const FrontierEntry& b) { return heapLess(a, b); });
}

void MotionTree::rescoreAll() {
    ++m_counters.rescores;
    std::uint32_t active = 0;
    for (int s = 0; s < kMaxRocketSlots; ++s) {
        if (m_rockets[static_cast<std::size_t>(s)].active) {
            active |= 1u << static_cast<unsigned>(s);
        }
    }
    m_frontier.clear();
    TreeNode& root = m_pool[m_root];
    root.health = m_root_health;
    // The walk below also re-derives the box of node starts (it shrinks after a commit).
    m_starts_min = m_starts_max = root.placement.position;
    if (expandable(root)) {
        m_frontier.push_back({root.priority, m_sequence++, m_root, root.generation});
    }
    // Pre-order from the root: a parent is always scored before its children.
    m_stack.clear();
    m_stack.push_back(m_root);
    while (!m_stack.empty()) {
        const NodeIndex i = m_stack.back();
        m_stack.pop_back();
        TreeNode& n = m_pool[i];
        if (i != m_root) {
            includeStart(n.placement.position);
            n.own_hits &= active;
            scoreNode(i);
            if (expandable(n)) {
                m_frontier.push_back({n.priority, m_sequence++, i, n.generation});
            }
        }
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            m_stack.push_back(c);
        }
    }
    std::make_heap(m_frontier.begin(), m_frontier.end(),
                   [](const FrontierEntry& a, const FrontierEntry& b) { return heapLess(a, b); });
}

void MotionTree::expand(NodeIndex index) {
    const motion::MotionLibrary& lib = *m_context.library;
    TreeNode& n = m_pool[index];
    const motion::Clip& clip = lib.clip(n.clip);
    const motion::Placement next_placement = n.placement.compose(lib.successorPlacement(n.clip));
    const float t_rel = n.t_rel_s + static_cast<float>(lib.advanceSeconds(n.clip));
    std::uint32_t active = 0;
    for (int s = 0; s < kMaxRocketSlots; ++s) {
        if (m_rockets[static_cast<std::size_t>(s)].active) {
            active |= 1u << static_cast<unsigned>(s);
        }
    }
    includeStart(next_placement.position);
    NodeIndex last_child = kNoNode;
    for (int next : clip.next) {
        const NodeIndex ci = m_pool.allocate();
        TreeNode& c = m_pool[ci];
        c.parent = index;
        c.clip = static_cast<std::uint16_t>(next);
        c.depth = static_cast<std::uint16_t>(n.depth + 1);
        c.t_rel_s = t_rel;
        c.placement = next_placement;
        const double start_s = m_root_time_s + t_rel;
        const int frames = lib.clip(next).frameCount();
        const std::optional<int> hit = world::firstCollidingFrame(
            *m_context.scene, *m_context.volumes, next, next_placement, start_s, 0, frames);
        if (hit) {
            c.flags |= TreeNode::kCollided;
            c.collision_frame = static_cast<std::uint8_t>(std::min(*hit, 255));
        } else if (active != 0) {
            c.own_hits = predictHits(next, next_placement, start_s, active);
        }
        if (last_child == kNoNode) {
            n.first_child = ci;
        } else {
            m_pool[last_child].next_sibling = ci;
        }
        last_child = ci;
        scoreNode(ci);
        if (expandable(c)) {
            pushFrontier(ci);
        }
    }
    n.flags |= TreeNode::kExpanded;
    propagateDoom(index);
}

void MotionTree::propagateDoom(NodeIndex index) {
    // A node all of whose children are dead leads nowhere: mark it, then look at its parent.
    // The root is never marked (it plays already); commit handles a root with no live child.
    while (index != kNoNode && index != m_root) {
        TreeNode& n = m_pool[index];
        if (n.first_child == kNoNode || n.dead()) {
            return;
        }
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            if (!m_pool[c].dead()) {
                return;
            }
        }
        n.flags |= TreeNode::kDoomed;
        n.priority = 0.0f;
        index = n.parent;
    }
}

std::int64_t MotionTree::grow(PlanBudget& budget) {
    std::int64_t done = 0;
    const glm::vec2 box_min = m_starts_min;
    const glm::vec2 box_max = m_starts_max;
    const auto less = [](const FrontierEntry& a, const FrontierEntry& b) { return heapLess(a, b); };
    while (!m_frontier.empty() && budget.allowsAnother()) {
        const FrontierEntry top = m_frontier.front();
        const TreeNode& n = m_pool[top.index];
        if (n.generation != top.generation || !expandable(n)) {
            std::pop_heap(m_frontier.begin(), m_frontier.end(), less);
            m_frontier.pop_back();
            continue;
        }
        if (m_pool.available() < m_context.library->clip(n.clip).next.size()) {
            ++m_counters.pool_full;
            break;
        }
        std::pop_heap(m_frontier.begin(), m_frontier.end(), less);
        m_frontier.pop_back();
        expand(top.index);
        budget.spend();
        ++done;
    }
    m_counters.expansions_total += done;
    m_counters.expansions_since_commit += done;
    // The tree spread: a rocket left out by setThreats may now come within reach of the new
    // nodes. Take it now, so that no commit scores a node without it.
    if (m_starts_min != box_min || m_starts_max != box_max) {
        trackRocketsNowInReach();
    }
    return done;
}

void MotionTree::trackRocketsNowInReach() {
    bool changed = false;
    for (auto it = m_out_of_reach.begin(); it != m_out_of_reach.end();) {
        if (withinReach(*it)) {
            changed = trackRocket(*it) || changed;
            it = m_out_of_reach.erase(it);
        } else {
            ++it;
        }
    }
    if (changed) {
        updateDodging();
        rescoreAll();
    }
}

void MotionTree::freeSubtree(NodeIndex index) {
    m_stack.clear();
    m_stack.push_back(index);
    while (!m_stack.empty()) {
        const NodeIndex i = m_stack.back();
        m_stack.pop_back();
        for (NodeIndex c = m_pool[i].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            m_stack.push_back(c);
        }
        m_pool.release(i);
    }
}

void MotionTree::evaluate() const {
    // Post-order over the tree: children before parents (reverse of a pre-order).
    m_order.clear();
    m_stack.clear();
    m_stack.push_back(m_root);
    while (!m_stack.empty()) {
        const NodeIndex i = m_stack.back();
        m_stack.pop_back();
        m_order.push_back(i);
        for (NodeIndex c = m_pool[i].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            m_stack.push_back(c);
        }
    }
    constexpr float kNone = -std::numeric_limits<float>::infinity();
    for (auto it = m_order.rbegin(); it != m_order.rend(); ++it) {
        const NodeIndex i = *it;
        const TreeNode& n = m_pool[i];
        const std::size_t k = static_cast<std::size_t>(i);
        if (n.dead()) {
            m_score_value[k] = 0.0f;
            m_score_health[k] = kNone;
            m_score_avoid[k] = kNone;
            continue;
        }
        // Figure 6.6: a node's value is its priority plus its best child's value.
        float best_value = 0.0f;
        // Dodging: the best leaf below, by health then by the path's minimum avoid rate.
        float best_health = kNone;
        float best_avoid = kNone;
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            const std::size_t ck = static_cast<std::size_t>(c);
            best_value = std::max(best_value, m_score_value[ck]);
            if (m_score_health[ck] > best_health ||
                (m_score_health[ck] == best_health && m_score_avoid[ck] > best_avoid)) {
                best_health = m_score_health[ck];
                best_avoid = m_score_avoid[ck];
            }
        }
        m_score_value[k] = std::max(0.0f, n.priority) + best_value;
        if (best_health == kNone) {  // a leaf: no live child
            // Health at the common horizon: the leaf's own prediction, less the rockets that
            // would still hit it if the avatar held the leaf's last pose afterwards.
            best_health =
                n.health - m_settings.damage_per_hit * static_cast<float>(popcount(tailHits(n)));
            best_avoid = n.min_avoid;
        }
        m_score_health[k] = best_health;
        m_score_avoid[k] = best_avoid;
    }
}

NodeIndex MotionTree::chooseChild() const {
    const TreeNode& root = m_pool[m_root];
    if (root.first_child == kNoNode) {
        return kNoNode;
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
        return best;
    }
    evaluate();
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
                a = dodge ? m_score_health[static_cast<std::size_t>(c)]
                          : m_score_value[static_cast<std::size_t>(c)];
                b = dodge ? m_score_avoid[static_cast<std::size_t>(c)] : 0.0f;

                break;
            case Analysis::BestSubtree: {
                // Mean leaf health, then mean avoid rate of all nodes (command: mean priority).
                double leaf_health = 0.0;
                double avoid = 0.0;
                double priority = 0.0;
                int leaves = 0;
                int nodes = 0;
                m_stack.clear();
                m_stack.push_back(c);
                while (!m_stack.empty()) {
                    const NodeIndex i = m_stack.back();
                    m_stack.pop_back();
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
                        m_stack.push_back(y);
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
    return best;
}

NodeIndex MotionTree::bestChild() const {
    return chooseChild();
}

std::vector<NodeIndex> MotionTree::bestPath() const {
    std::vector<NodeIndex> path;
    NodeIndex c = chooseChild();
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
            const bool better = dodge ? (m_score_health[yk] > m_score_health[nk] ||
                                         (m_score_health[yk] == m_score_health[nk] &&
                                          m_score_avoid[yk] > m_score_avoid[nk]))
                                      : m_score_value[yk] > m_score_value[nk];
            if (better) {
                next = y;
            }
        }
        c = next;
    }
    return path;
}

motion::MotionSegment MotionTree::commit() {
    if (m_pool[m_root].first_child == kNoNode) {
        // An empty tree at commit time (no budget yet, or a fresh reset): expand the root now,
        // beyond the budget, so the avatar always has a next clip.
        ++m_counters.forced_expansions;
        m_pool[m_root].flags &= static_cast<std::uint8_t>(~TreeNode::kCollided);
        expand(m_root);
        trackRocketsNowInReach();
    }
    const NodeIndex chosen = chooseChild();
    if (m_pool[chosen].dead()) {
        ++m_counters.all_collided_commits;
    }
    const std::size_t before = m_pool.used();
    // Free the other subtrees and the old root.
    for (NodeIndex c = m_pool[m_root].first_child; c != kNoNode;) {
        const NodeIndex next = m_pool[c].next_sibling;
        if (c != chosen) {
            freeSubtree(c);
        }
        c = next;
    }
    m_pool.release(m_root);
    // Re-root: times and depths become relative to the new root.
    TreeNode& root = m_pool[chosen];
    const float delta = root.t_rel_s;
    m_root_time_s += delta;
    m_root = chosen;
    root.parent = kNoNode;
    root.next_sibling = kNoNode;
    // It plays regardless: as the root it may grow again.
    root.flags &= static_cast<std::uint8_t>(~(TreeNode::kCollided | TreeNode::kDoomed));
    std::int64_t max_depth = 0;
    m_stack.clear();
    m_stack.push_back(chosen);
    while (!m_stack.empty()) {
        const NodeIndex i = m_stack.back();
        m_stack.pop_back();
        TreeNode& n = m_pool[i];
        n.t_rel_s -= delta;
        n.depth = static_cast<std::uint16_t>(n.depth - 1);
        max_depth = std::max<std::int64_t>(max_depth, n.depth);
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            m_stack.push_back(c);
        }
    }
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
