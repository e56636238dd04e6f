#include "ReferencePlanner.h"

#include "motion/MotionLibrary.h"
#include "planner/PriorityTerms.h"
#include "world/AvatarCollision.h"
#include "world/ClipVolumes.h"
#include "world/SegmentHitsBox.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>

namespace feint::bench {
namespace {

using planner::Strategy;

int popcount(std::uint32_t v) {
    return static_cast<int>(std::bitset<32>(v).count());
}

}  // namespace

ReferencePlanner::ReferencePlanner(const planner::PlannerContext& context,
                                   const planner::PlannerSettings& settings)
    : m_context(context),
      m_settings(settings),
      m_capacity(static_cast<std::size_t>(std::max(settings.node_capacity, 16))) {}

ReferencePlanner::~ReferencePlanner() = default;

void ReferencePlanner::reset(const motion::MotionSegment& playing, float health) {
    m_frontier.clear();
    for (Slot& s : m_slots) {
        s.active = false;
    }
    m_root = std::make_unique<Node>();
    m_root->clip = playing.clip;
    m_root->placement = playing.placement;
    m_root->health = health;
    m_nodes = 1;
    m_root_time_s = playing.start_time_s;
    m_root_health = health;
    m_cameras.clear();
    push(*m_root);
}

motion::MotionSegment ReferencePlanner::playing() const {
    return {m_root->clip, m_root_time_s, m_root->placement};
}

double ReferencePlanner::commitTime() const {
    return m_root_time_s + m_context.library->advanceSeconds(m_root->clip);
}

bool ReferencePlanner::dodging() const {
    return !m_cameras.empty() ||
           std::any_of(m_slots.begin(), m_slots.end(), [](const Slot& s) { return s.active; });
}

std::uint32_t ReferencePlanner::activeSlots() const {
    std::uint32_t active = 0;
    for (int s = 0; s < kSlots; ++s) {
        if (m_slots[static_cast<std::size_t>(s)].active) {
            active |= 1u << static_cast<unsigned>(s);
        }
    }
    return active;
}

bool ReferencePlanner::expandable(const Node& n) const {
    const float horizon = m_settings.horizonS(following());
    return !n.dead() && !n.expanded &&
           (m_settings.max_depth == 0 || n.depth < m_settings.max_depth) &&
           (horizon <= 0.0f || n.t_rel_s < horizon);
}

void ReferencePlanner::push(Node& n) {
    float key = n.w_expand;
    if (m_settings.strategy(dodging()) == Strategy::BreadthFirst) {
        key = -static_cast<float>(n.depth);
    } else if (n.w_expand <= 0.0f && !n.dead() && m_command) {
        // A node that makes no way is expanded as if it had made a little (MotionTree's rule).
        key = planner::kNoWayExpansionM * n.m_path * temporal(n) *
              planner::bloodFactor(m_settings.mu_blood, m_root_health, n.health);
    }
    m_frontier.push_back({key, m_sequence++, &n});
    std::push_heap(m_frontier.begin(), m_frontier.end(), [](const Waiting& a, const Waiting& b) {
        return a.priority != b.priority ? a.priority < b.priority : a.sequence > b.sequence;
    });
}

void ReferencePlanner::setCommand(std::optional<glm::vec2> direction) {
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
    m_command = direction;
    // A tree grown for another direction would starve the new one: over half the capacity,
    // keep only the root's children.
    if (m_nodes * 2 > m_capacity) {
        for (const std::unique_ptr<Node>& child : m_root->children) {
            for (const std::unique_ptr<Node>& g : child->children) {
                m_nodes -= countNodes(*g);
            }
            child->children.clear();
            child->expanded = false;
            child->doomed = false;
        }
    }
    rescore();
}

void ReferencePlanner::setHealth(float health) {
    if (health == m_root_health) {
        return;
    }
    m_root_health = health;
    rescore();
}

void ReferencePlanner::setThreats(const planner::Threats& threats) {
    bool changed = false;
    for (Slot& slot : m_slots) {
        if (slot.active &&
            std::none_of(threats.rockets.begin(), threats.rockets.end(),
                         [&](const planner::RocketThreat& r) { return r.id == slot.rocket.id; })) {
            slot.active = false;
            changed = true;
        }
    }
    for (const planner::RocketThreat& rocket : threats.rockets) {
        if (std::any_of(m_slots.begin(), m_slots.end(),
                        [&](const Slot& s) { return s.active && s.rocket.id == rocket.id; })) {
            continue;
        }
        auto free_slot =
            std::find_if(m_slots.begin(), m_slots.end(), [](const Slot& s) { return !s.active; });
        if (free_slot == m_slots.end()) {
            continue;
        }
        free_slot->active = true;
        free_slot->rocket = rocket;
        free_slot->end = rocket.positionAt(rocket.end_time_s);
        const std::uint32_t bit = 1u << static_cast<unsigned>(free_slot - m_slots.begin());
        // Every node against the new rocket.
        std::vector<Node*> stack;
        for (const std::unique_ptr<Node>& c : m_root->children) {
            stack.push_back(c.get());
        }
        while (!stack.empty()) {
            Node* n = stack.back();
            stack.pop_back();
            if (!n->dead()) {
                n->own_hits |= hitsOf(n->clip, n->placement, m_root_time_s + n->t_rel_s, bit);
            }
            for (const std::unique_ptr<Node>& c : n->children) {
                stack.push_back(c.get());
            }
        }
        changed = true;
    }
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
    if (changed) {
        rescore();
    }
}

std::uint32_t ReferencePlanner::hitsOf(int clip, const motion::Placement& placement, double start_s,
                                       std::uint32_t slots) const {
    const motion::MotionLibrary& lib = *m_context.library;
    const int frames = lib.clip(clip).frameCount();
    const double dt = 1.0 / lib.fps();
    const double end_s = start_s + (frames - 1) * dt;
    std::uint32_t hits = 0;
    motion::PartBoxes boxes{};
    for (int slot = 0; slot < kSlots; ++slot) {
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        const Slot& s = m_slots[static_cast<std::size_t>(slot)];
        if ((slots & bit) == 0 || !s.active) {
            continue;
        }
        // The frames the rocket flies through: frame f stands for [start + f dt, start +
        // (f + 1) dt); the rocket's path over each is swept against every part box.
        const double a = std::max(start_s, s.rocket.launch_time_s);
        const double b = std::min(end_s + dt, s.rocket.end_time_s);
        if (a > b) {
            continue;
        }
        const int first = std::max(0, static_cast<int>(std::floor((a - start_s) / dt)));
        const int last = std::min(frames - 1, static_cast<int>(std::floor((b - start_s) / dt)));
        for (int f = first; f <= last && (hits & bit) == 0; ++f) {
            const glm::vec3 p0 = s.rocket.positionAt(std::max(a, start_s + f * dt));
            const glm::vec3 p1 = s.rocket.positionAt(std::min(b, start_s + (f + 1) * dt));
            m_context.volumes->partBoxes(clip, f, placement, boxes);
            for (const motion::Aabb& box : boxes) {
                if (world::segmentHitsBox(p0, p1, box)) {
                    hits |= bit;
                    break;
                }
            }
        }
    }
    return hits;
}

std::uint32_t ReferencePlanner::tailHits(const Node& n) const {
    if (!m_settings.common_horizon) {
        return 0;
    }
    // The rockets that would still hit the leaf's last frame (its bound) were the avatar to
    // hold that pose until each rocket's predicted end: the common horizon of the analysis.
    const motion::MotionLibrary& lib = *m_context.library;
    const int frames = lib.clip(n.clip).frameCount();
    const double end_s = m_root_time_s + n.t_rel_s + (frames - 1) / static_cast<double>(lib.fps());
    const motion::Aabb bound = m_context.volumes->frameBound(n.clip, frames - 1, n.placement);
    std::uint32_t hits = 0;
    for (int slot = 0; slot < kSlots; ++slot) {
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        const Slot& s = m_slots[static_cast<std::size_t>(slot)];
        if (!s.active || (n.path_hits & bit) != 0) {
            continue;
        }
        const double a = std::max(end_s, s.rocket.launch_time_s);
        if (a < s.rocket.end_time_s &&
            world::segmentHitsBox(s.rocket.positionAt(a), s.rocket.positionAt(s.rocket.end_time_s),
                                  bound)) {
            hits |= bit;
        }
    }
    return hits;
}

void ReferencePlanner::score(Node& n) {
    const motion::MotionLibrary& lib = *m_context.library;
    const bool parent_is_root = n.parent == m_root.get();
    const float parent_m_path = parent_is_root ? 1.0f : n.parent->m_path;
    const float parent_min_avoid = parent_is_root ? 1.0f : n.parent->min_avoid;
    const std::uint32_t parent_hits = parent_is_root ? 0u : n.parent->path_hits;

    const motion::Placement end = n.placement.compose(lib.successorPlacement(n.clip));
    const glm::vec3 pos3{end.position.x, m_settings.body_height_m, end.position.y};
    float avoid = 1.0f;
    for (const Slot& s : m_slots) {
        if (s.active) {
            avoid = std::min(avoid, planner::rocketAvoidRate(s.rocket.origin, s.end, pos3,
                                                             m_settings.alert_range_m));
        }
    }
    for (const planner::CameraThreat& camera : m_cameras) {
        avoid = std::min(avoid, planner::userAvoidRate(camera.position, camera.view, pos3,
                                                       m_settings.alert_range_m));
    }
    const glm::vec2 avatar = m_root->placement.position;
    const glm::vec2 origin =
        m_root->placement.compose(lib.successorPlacement(m_root->clip)).position;
    float position = m_settings.idle_match;
    if (m_command) {
        position = planner::positionMatch(*m_command, origin, end.position);
    } else if (glm::distance(avatar, end.position) <= m_settings.still_radius_m) {
        position = 1.0f;
    }
    const float mu = lib.clip(n.clip).preference;

    n.avoid = avoid;
    n.min_avoid = std::min(parent_min_avoid, avoid);
    n.path_hits = parent_hits | n.own_hits;
    n.health =
        m_root_health - m_settings.damage_per_hit * static_cast<float>(popcount(n.path_hits));
    const float path_position = m_command ? 1.0f : position;  // as MotionTree::scoreNode
    const float own_position = m_command ? position : 1.0f;
    n.m_path = parent_m_path * path_position * avoid * mu;
    if (n.dead()) {
        n.priority = 0.0f;
        n.w_expand = 0.0f;
        return;
    }
    n.w_expand = n.m_path * own_position * temporal(n) *
                 planner::bloodFactor(m_settings.mu_blood, m_root_health, n.health);
    n.priority = n.w_expand;
    if (following()) {
        // The way gained over the node's start (where its parent's clip ends).
        n.priority = n.m_path *
                     (position - planner::positionMatch(*m_command, origin, n.placement.position));
    }
}

float ReferencePlanner::temporal(const Node& n) const {
    switch (m_settings.strategy(dodging())) {
        case Strategy::GoalOnly:
            return 1.0f;
        case Strategy::BreadthFirst:  // expands by depth (push), scores as goal+aging
        case Strategy::GoalAging:
        case Strategy::GoalDepthAging:
            return planner::agingFactor(m_settings.muAging(following()), n.t_rel_s, 0.0);
        case Strategy::GoalDepth:
            return planner::depthFactor(m_settings.mu_depth, n.t_rel_s, 0.0);
    }
    return 1.0f;
}

void ReferencePlanner::rescore() {
    const std::uint32_t active = activeSlots();
    m_frontier.clear();
    m_root->health = m_root_health;
    if (expandable(*m_root)) {
        push(*m_root);
    }
    // A parent before its children (the same walk as MotionTree, so that equal priorities
    // are taken in the same order).
    std::vector<Node*> stack{m_root.get()};
    while (!stack.empty()) {
        Node* n = stack.back();
        stack.pop_back();
        if (n != m_root.get()) {
            n->own_hits &= active;
            score(*n);
            if (expandable(*n)) {
                push(*n);
            }
        }
        for (const std::unique_ptr<Node>& c : n->children) {
            stack.push_back(c.get());
        }
    }
}

void ReferencePlanner::expand(Node& n) {
    const motion::MotionLibrary& lib = *m_context.library;
    const motion::Placement next_placement = n.placement.compose(lib.successorPlacement(n.clip));
    const float t_rel = n.t_rel_s + static_cast<float>(lib.advanceSeconds(n.clip));
    const std::uint32_t active = activeSlots();
    for (int next : lib.clip(n.clip).next) {
        auto child = std::make_unique<Node>();
        Node& c = *child;
        c.parent = &n;
        c.clip = next;
        c.depth = n.depth + 1;
        c.t_rel_s = t_rel;
        c.placement = next_placement;
        const double start_s = m_root_time_s + t_rel;
        const std::optional<int> hit = world::firstCollidingFrameBruteForce(
            *m_context.scene, *m_context.volumes, next, next_placement, start_s, 0,
            lib.clip(next).frameCount());
        if (hit) {
            c.collided = true;
            c.collision_frame = std::min(*hit, 255);
        } else if (active != 0) {
            c.own_hits = hitsOf(next, next_placement, start_s, active);
        }
        n.children.push_back(std::move(child));
        ++m_nodes;
        score(c);
        if (expandable(c)) {
            push(c);
        }
    }
    n.expanded = true;
    markDoomed(&n);
}

void ReferencePlanner::markDoomed(Node* n) {
    while (n != nullptr && n != m_root.get()) {
        if (n->children.empty() || n->dead()) {
            return;
        }
        for (const std::unique_ptr<Node>& c : n->children) {
            if (!c->dead()) {
                return;
            }
        }
        n->doomed = true;
        n->priority = 0.0f;
        n->w_expand = 0.0f;
        n = n->parent;
    }
}

std::int64_t ReferencePlanner::grow(planner::PlanBudget& budget) {
    const auto less = [](const Waiting& a, const Waiting& b) {
        return a.priority != b.priority ? a.priority < b.priority : a.sequence > b.sequence;
    };
    std::int64_t done = 0;
    while (!m_frontier.empty() && budget.allowsAnother()) {
        Node& n = *m_frontier.front().node;
        if (!expandable(n)) {
            std::pop_heap(m_frontier.begin(), m_frontier.end(), less);
            m_frontier.pop_back();
            continue;
        }
        if (m_capacity - m_nodes < m_context.library->clip(n.clip).next.size()) {
            break;  // the capacity is spent: keep working with the tree there is
        }
        std::pop_heap(m_frontier.begin(), m_frontier.end(), less);
        m_frontier.pop_back();
        expand(n);
        budget.spend();
        ++done;
    }
    m_expansions += done;
    return done;
}

std::size_t ReferencePlanner::countNodes(const Node& n) const {
    std::size_t count = 1;
    for (const std::unique_ptr<Node>& c : n.children) {
        count += countNodes(*c);
    }
    return count;
}

void ReferencePlanner::evaluate(Node& n) const {
    constexpr float kNone = -std::numeric_limits<float>::infinity();
    for (const std::unique_ptr<Node>& c : n.children) {
        evaluate(*c);
    }
    if (n.dead()) {
        n.value = 0.0f;
        n.best_health = kNone;
        n.best_avoid = kNone;
        return;
    }
    // Figure 6.6; and the best leaf below by health, then by its path's minimum avoid rate.
    float best_value = 0.0f;
    float best_health = kNone;
    float best_avoid = kNone;
    for (const std::unique_ptr<Node>& c : n.children) {
        best_value = std::max(best_value, c->value);
        if (c->best_health > best_health ||
            (c->best_health == best_health && c->best_avoid > best_avoid)) {
            best_health = c->best_health;
            best_avoid = c->best_avoid;
        }
    }
    n.value = n.priority + best_value;
    if (best_health == kNone) {
        best_health =
            n.health - m_settings.damage_per_hit * static_cast<float>(popcount(tailHits(n)));
        best_avoid = n.min_avoid;
    }
    n.best_health = best_health;
    n.best_avoid = best_avoid;
}

ReferencePlanner::Node* ReferencePlanner::choose() {
    const motion::MotionLibrary& lib = *m_context.library;
    std::vector<std::unique_ptr<Node>>& children = m_root->children;
    if (std::all_of(children.begin(), children.end(),
                    [](const std::unique_ptr<Node>& c) { return c->dead(); })) {
        // Every child is dead: a doomed one (it collides only later), else the one that
        // collides latest, then the simplest.
        Node* best = children.front().get();
        for (const std::unique_ptr<Node>& c : children) {
            const int nf = c->doomed ? 1000 : c->collision_frame;
            const int bf = best->doomed ? 1000 : best->collision_frame;
            if (nf > bf ||
                (nf == bf && lib.clip(c->clip).preference > lib.clip(best->clip).preference)) {
                best = c.get();
            }
        }
        return best;
    }
    for (const std::unique_ptr<Node>& c : children) {
        evaluate(*c);
    }
    const bool dodge = dodging();
    Node* best = nullptr;
    float best_a = 0.0f;
    float best_b = 0.0f;
    float best_latency = 0.0f;
    for (const std::unique_ptr<Node>& c : children) {
        const Node& n = *c;
        if (n.dead()) {
            continue;
        }
        float a = 0.0f;
        float b = 0.0f;
        switch (m_settings.analysis) {
            case planner::Analysis::BestPath:
                a = dodge ? n.best_health : n.value;
                b = dodge ? n.best_avoid : 0.0f;
                break;
            case planner::Analysis::BestSubtree: {
                double leaf_health = 0.0;
                double avoid = 0.0;
                double priority = 0.0;
                int leaves = 0;
                int nodes = 0;
                std::vector<const Node*> stack{&n};
                while (!stack.empty()) {
                    const Node* x = stack.back();
                    stack.pop_back();
                    if (x->dead()) {
                        continue;
                    }
                    ++nodes;
                    avoid += x->avoid;
                    priority += std::max(0.0f, x->priority);
                    bool leaf = true;
                    for (const std::unique_ptr<Node>& y : x->children) {
                        leaf = leaf && y->dead();
                        stack.push_back(y.get());
                    }
                    if (leaf) {
                        ++leaves;
                        leaf_health += x->health;
                    }
                }
                a = dodge ? static_cast<float>(leaf_health / leaves)
                          : static_cast<float>(priority / nodes);
                b = dodge ? static_cast<float>(avoid / nodes) : 0.0f;
                break;
            }
            case planner::Analysis::RootChildren:
                a = dodge ? n.health : n.priority;
                b = dodge ? n.avoid : 0.0f;
                break;
        }
        const float latency = dodge && m_settings.prefer_short_clips_when_dodging
                                  ? static_cast<float>(lib.advanceSeconds(n.clip))
                                  : 0.0f;
        if (best == nullptr || a > best_a ||
            (a == best_a && (latency < best_latency || (latency == best_latency && b > best_b)))) {
            best = c.get();
            best_a = a;
            best_b = b;
            best_latency = latency;
        }
    }
    return best;
}

motion::MotionSegment ReferencePlanner::commit() {
    if (m_root->children.empty()) {
        // Nothing grown yet: expand the root now, beyond the budget.
        m_root->collided = false;
        expand(*m_root);
    }
    Node* chosen = choose();
    std::unique_ptr<Node> next;
    for (std::unique_ptr<Node>& c : m_root->children) {
        if (c.get() == chosen) {
            next = std::move(c);
        }
    }
    m_root = std::move(next);  // frees the old root and the other subtrees
    m_nodes = countNodes(*m_root);
    const float delta = m_root->t_rel_s;
    m_root_time_s += delta;
    m_root->parent = nullptr;
    m_root->collided = false;
    m_root->doomed = false;
    std::vector<Node*> stack{m_root.get()};
    while (!stack.empty()) {
        Node* n = stack.back();
        stack.pop_back();
        n->t_rel_s -= delta;
        n->depth -= 1;
        for (const std::unique_ptr<Node>& c : n->children) {
            stack.push_back(c.get());
        }
    }
    m_root->t_rel_s = 0.0f;
    m_root->own_hits = 0;
    m_root->path_hits = 0;
    m_root->m_path = 1.0f;
    m_root->min_avoid = 1.0f;
    rescore();
    return playing();
}

}  // namespace feint::bench
