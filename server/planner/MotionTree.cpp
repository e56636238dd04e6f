#include "planner/MotionTree.h"

#include "motion/MotionGraph.h"
#include "motion/MotionLibrary.h"
#include "planner/Popcount.h"
#include "planner/PriorityTerms.h"
#include "world/AvatarCollision.h"
#include "world/AvatarForecast.h"
#include "world/AvatarGrid.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"
#include "world/SegmentHitsBox.h"

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace feint::planner {

const motion::PlacementTransform& MotionTree::TransformCache::of(const motion::Placement& p) {
    if (!m_transform || p.position != m_placement.position || p.yaw != m_placement.yaw) {
        m_placement = p;
        m_transform.emplace(p);
    }
    return *m_transform;
}

MotionTree::MotionTree(const PlannerContext& context, const PlannerSettings& settings)
    : m_context(context),
      m_settings(settings),
      m_pool(static_cast<std::size_t>(std::max(settings.node_capacity, 16))) {
    m_reserve = settings.avoid_avatars && settings.avoid_avatars_reserve &&
                context.stops != nullptr && context.forecast != nullptr &&
                context.avatars != nullptr;
    // The margin (see reachMarginM()): a node's frames stay within the farthest ground point
    // of its clip from its start, and its parts within the clip's bound around it. A tree
    // never holds a knockout clip (Clip::knockout): only a knockout plays one.
    const motion::MotionLibrary& lib = *context.library;
    float step = 0.0f;
    float body = 0.0f;
    for (int id = 1; id <= static_cast<int>(lib.clips().size()); ++id) {
        const motion::Clip& clip = lib.clip(id);
        if (clip.knockout) {
            continue;
        }
        for (const motion::Placement& g : clip.ground) {
            step = std::max(step, glm::length(g.position));
        }
        const motion::Aabb b = context.volumes->clipBound(id, {}, 0, clip.frameCount());
        body = std::max({body, -b.min.x, b.max.x, -b.min.z, b.max.z});
    }
    m_body_reach_m = step + body;
    m_body_radius_m = body * std::sqrt(2.0f);
    for (int id = 1; id <= static_cast<int>(lib.clips().size()); ++id) {
        const double advance_s = lib.advanceSeconds(id);
        if (advance_s > 0.0 && !lib.clip(id).knockout) {
            m_max_start_speed_mps = std::max(
                m_max_start_speed_mps,
                static_cast<float>(glm::length(lib.successorPlacement(id).position) / advance_s));
        }
    }
    m_margin_m = m_body_reach_m + settings.alert_range_m;
    m_exits = context.graph != nullptr &&
              context.graph->settings().kind == motion::MotionGraphKind::Exits;
    m_warps = context.graph != nullptr &&
              context.graph->settings().kind == motion::MotionGraphKind::Warps;
    m_warps_now = m_warps;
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

void MotionTree::rocketsNear(const RocketIndex& index) const {
    if (!m_settings.filter_threats_by_reach) {
        m_rockets_near.resize(index.rockets().size());
        for (std::size_t i = 0; i < m_rockets_near.size(); ++i) {
            m_rockets_near[i] = static_cast<std::uint32_t>(i);
        }
        return;
    }
    const glm::vec2 margin(m_margin_m);
    index.near(m_starts_min - margin, m_starts_max + margin, m_rockets_near);
}

void MotionTree::rocketsNearFrom(const RocketIndex& index, std::uint32_t id) const {
    m_rockets_near.clear();
    if (!m_settings.filter_threats_by_reach) {
        index.appendFrom(id, m_rockets_near);
        return;
    }
    const glm::vec2 margin(m_margin_m);
    index.appendNearFrom(id, m_starts_min - margin, m_starts_max + margin, m_rockets_near);
}

void MotionTree::reset(const motion::MotionSegment& playing, float health) {
    ++m_version;
    m_threat_rockets.reset();
    m_full_look = true;
    m_seen_below = 0;
    m_waiting.clear();
    m_pool.clear();
    m_frontier.clear();
    for (RocketSlot& slot : m_rockets) {
        slot.active = false;
    }
    refreshActive();
    m_added_slots = 0;
    m_removed.clear();
    m_cameras_changed = false;
    m_root = m_pool.allocate();
    TreeNode& root = m_pool[m_root];
    root.clip = static_cast<std::uint16_t>(playing.clip);
    root.placement = playing.placement;
    root.health = health;
    m_root_time_s = playing.start_time_s;
    m_root_health = health;
    m_origin = endPosition(motion::PlacementTransform(root.placement), root.clip);
    m_starts_min = m_starts_max = playing.placement.position;
    m_counters = TreeCounters{};
    m_cameras.clear();
    updateDodging();
    pushFrontier(m_root, root.priority);
}

void MotionTree::restart(const motion::MotionSegment& playing) {
    const TreeCounters kept = m_counters;
    reset(playing, m_root_health);
    m_counters = kept;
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

void MotionTree::refreshActive() {
    ActiveRockets& a = m_active;
    a.count = 0;
    a.mask = 0;
    a.latest_end_s = -1e300;
    a.segments.clear();
    for (int slot = 0; slot < kMaxRocketSlots; ++slot) {
        const RocketSlot& rs = m_rockets[static_cast<std::size_t>(slot)];
        if (!rs.active) {
            continue;
        }
        const std::size_t k = static_cast<std::size_t>(a.count++);
        a.slot[k] = slot;
        a.id[k] = rs.rocket.id;
        a.mask |= 1u << static_cast<unsigned>(slot);
        a.segments.add(rs.rocket.origin, rs.end);
        a.end_time_s[k] = rs.rocket.end_time_s;
        a.latest_end_s = std::max(a.latest_end_s, rs.rocket.end_time_s);
    }
}

void MotionTree::updateDodging() {
    m_dodging = !m_cameras.empty() || m_active.mask != 0;  // refreshActive keeps the mask
}

bool MotionTree::expandable(const TreeNode& n) const {
    const float horizon = m_settings.horizonS(following());
    return (n.flags & TreeNode::kInUse) != 0 && !n.dead() && (!n.expanded() || widenable(n)) &&
           (m_settings.max_depth == 0 || n.depth < m_settings.max_depth) &&
           (horizon <= 0.0f || n.t_rel_s < horizon);
}

bool MotionTree::widenable(const TreeNode& n) const {
    return m_warps_now && (n.flags & TreeNode::kCoreOnly) != 0 &&
           n.depth + 1 <= m_settings.warp_depth;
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
    m_loop = {0, 0};
    // A tree grown for another direction is mostly useless for this one, and a full pool would
    // leave no room to explore the new one: when over half full, keep only the root's children.
    if (changed && m_pool.used() * 2 > m_pool.limit()) {
        pruneBelowRootChildren();
        ++m_counters.command_prunes;
    }
    rescoreAll();
}

void MotionTree::pruneBelowRootChildren() {
    for (NodeIndex c = m_pool[m_root].first_child; c != kNoNode; c = m_pool[c].next_sibling) {
        TreeNode& child = m_pool[c];
        freeChildren(c);
        child.flags &= static_cast<std::uint8_t>(~(TreeNode::kExpanded | TreeNode::kDoomed));
    }
}

void MotionTree::breakLoop(int source_a, int source_b) {
    m_loop = {source_a, source_b};
    ++m_counters.loops_broken;
    rescoreAll();
}

void MotionTree::setHealth(float health) {
    if (health == m_root_health) {
        return;
    }
    m_root_health = health;
    rescoreAll();
}

const MotionTree::ThreatChanges& MotionTree::changesFor(const Threats& threats, bool rank) const {
    if (threats.serial == 0 || threats.serial != m_changes_serial ||
        m_version != m_changes_version) {
        threatChanges(threats, m_changes, rank);
        m_changes_work = 0;  // threatWork tells it, for this look
        ++m_counters.threat_looks;
        m_changes_serial = threats.serial;
        m_changes_version = m_version;
    } else if (rank && m_changes.unranked) {
        // The same look, ranked now: only the ranking is left (what it ranks is what it took).
        rankTaken(threats, m_changes);
    }
    return m_changes;
}

void MotionTree::threatChanges(const Threats& threats, ThreatChanges& changes, bool rank) const {
    changes.unranked = false;
    changes.ended_slots = 0;
    changes.evicted_slots = 0;
    changes.taken.clear();
    changes.waiting.clear();
    changes.out_of_reach = 0;
    changes.passed_over = 0;
    // A tracked rocket still alive is among the live ones (the tracked ids are kept side by
    // side by refreshActive: the slots themselves stay cold).
    const std::shared_ptr<const RocketIndex> index = rocketIndexOf(threats);
    const std::size_t tracked_count = static_cast<std::size_t>(m_active.count);
    const auto tracked = m_active.id.begin();
    const auto tracked_end = tracked + static_cast<std::ptrdiff_t>(tracked_count);
    std::uint32_t alive_slots = 0;
    for (std::size_t k = 0; k < tracked_count; ++k) {
        if (index->contains(m_active.id[k])) {
            alive_slots |= 1u << static_cast<unsigned>(m_active.slot[k]);
        }
    }
    changes.seen_below = std::max(m_seen_below, index->endId());
    // The untracked rockets within reach. Since the last look they are the ones it left
    // waiting (within reach, slots full) and still alive, and the ones launched since: a rocket
    // it found out of reach comes within reach only as the tree spreads, and
    // trackRocketsNowInReach has looked at it then. A first look (and one after a reset) takes
    // every rocket the index finds near the reach box.
    std::vector<std::uint32_t>& candidates = m_rockets_near;
    const auto untrackedWithinReach = [&](std::uint32_t position) {
        const RocketThreat& rocket = threats.rockets[position];
        return std::find(tracked, tracked_end, rocket.id) == tracked_end && withinReach(rocket);
    };
    bool any_new = false;
    if (m_full_look) {
        rocketsNear(*index);
        for (const std::uint32_t i : candidates) {
            if (untrackedWithinReach(i)) {
                changes.taken.push_back(i);
            }
        }
        any_new = !changes.taken.empty();
    } else {
        // The rockets launched since: a few by a scan of their flights' bounds, many (a
        // crowd's launchers firing together) through the grid. None of them is tracked yet.
        if (index->countFrom(m_seen_below) > kNewRocketsByGrid) {
            rocketsNear(*index);
        } else {
            rocketsNearFrom(*index, m_seen_below);
        }
        for (const std::uint32_t i : candidates) {
            const RocketThreat& rocket = threats.rockets[i];
            if (rocket.id >= m_seen_below && withinReach(rocket)) {
                changes.taken.push_back(i);
            }
        }
        any_new = !changes.taken.empty();
        // Those that waited (never tracked ones) are within reach still unless the box of node
        // starts shrank.
        const bool same_reach = glm::all(glm::lessThanEqual(m_starts_min, m_look_starts_min)) &&
                                glm::all(glm::greaterThanEqual(m_starts_max, m_look_starts_max));
        for (const std::uint32_t id : m_waiting) {
            const std::int64_t position = index->positionOf(id);
            if (position >= 0 &&
                (same_reach || withinReach(threats.rockets[static_cast<std::size_t>(position)]))) {
                changes.taken.push_back(static_cast<std::uint32_t>(position));
            }
        }
        std::sort(changes.taken.begin(), changes.taken.end());
    }
    changes.out_of_reach = static_cast<std::int64_t>(threats.rockets.size()) -
                           popcount(alive_slots) - static_cast<std::int64_t>(changes.taken.size());
    // Rockets that ended: tracked, no longer alive.
    changes.ended_slots = m_active.mask & ~alive_slots;
    // More rockets within reach than slots free: track the nearest, giving up the farthest
    // tracked ones for nearer newcomers (a crowd's sky is full of rockets aimed at others).
    const int active = popcount(alive_slots);
    if (active + static_cast<int>(changes.taken.size()) <= kMaxRocketSlots) {
        // every one taken
    } else if (!any_new && changes.ended_slots == 0 && m_look_root == m_root &&
               m_look_root_generation == m_pool[m_root].generation) {
        // Nothing new, nothing ended, the same root: the nearest are those tracked, as at the
        // last look, and the others wait on.
        changes.passed_over = static_cast<std::int64_t>(changes.taken.size());
        for (const std::uint32_t r : changes.taken) {
            changes.waiting.push_back(threats.rockets[r].id);
        }
        changes.taken.clear();
    } else if (!rank) {
        changes.unranked = true;  // taken: every candidate, more than the slots
    } else {
        rankTaken(threats, changes);
    }
    // Cameras move every tick; they count only when one moved noticeably.
    bool cameras_same = threats.cameras.size() == m_cameras.size();
    for (std::size_t i = 0; cameras_same && i < m_cameras.size(); ++i) {
        cameras_same = glm::distance(threats.cameras[i].position, m_cameras[i].position) < 0.05f &&
                       glm::distance(glm::normalize(threats.cameras[i].view),
                                     glm::normalize(m_cameras[i].view)) < 0.01f;
    }
    changes.cameras_moved = !cameras_same;
}

void MotionTree::rankTaken(const Threats& threats, ThreatChanges& changes) const {
    changes.unranked = false;
    using Ranked = RankedRocket;
    std::vector<Ranked>& ranked = m_ranked;
    ranked.clear();
    for (int k = 0; k < kMaxRocketSlots; ++k) {
        const RocketSlot& s = m_rockets[static_cast<std::size_t>(k)];
        if (s.active && (changes.ended_slots & (1u << static_cast<unsigned>(k))) == 0) {
            ranked.push_back({approach(s.rocket), k, 0});
        }
    }
    for (const std::uint32_t r : changes.taken) {
        ranked.push_back({approach(threats.rockets[r]), -1, r});
    }
    // Nearest first; at equal approach tracked ones before newcomers (the higher slot first),
    // newcomers in the order of their positions. A total order: no stable sort, whose buffer
    // is an allocation every ranking.
    std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
        if (a.approach != b.approach) {
            return a.approach < b.approach;
        }
        return a.slot != b.slot ? a.slot > b.slot : a.rocket < b.rocket;
    });
    changes.taken.clear();
    for (std::size_t i = 0; i < ranked.size(); ++i) {
        const bool kept = i < static_cast<std::size_t>(kMaxRocketSlots);
        if (ranked[i].slot >= 0 && !kept) {
            changes.evicted_slots |= 1u << static_cast<unsigned>(ranked[i].slot);
            changes.waiting.push_back(
                m_rockets[static_cast<std::size_t>(ranked[i].slot)].rocket.id);
        } else if (ranked[i].slot < 0 && kept) {
            changes.taken.push_back(ranked[i].rocket);
        } else if (ranked[i].slot < 0) {
            ++changes.passed_over;
            changes.waiting.push_back(threats.rockets[ranked[i].rocket].id);
        }
    }
}

float MotionTree::approach(const RocketThreat& rocket) const {
    const glm::vec3 p = avoidPoint(m_pool[m_root].placement.position);
    const glm::vec3 a = rocket.origin;
    const glm::vec3 ab = rocket.positionAt(rocket.end_time_s) - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::distance(p, a + t * ab);
}

std::int64_t MotionTree::threatWork(const Threats& threats) const {
    // A tree left waiting since a look that found work: nothing it found has been taken, so it
    // is all still to take (but for rockets that ended since, which only the look it will
    // take tells), and the tree is as it was then. Most of a crowd's trees wait a few ticks
    // at a time, and a look reads a tree's cold state: asking them again is most of the work.
    if (threats.serial != 0 && m_changes_serial != 0 && m_changes_version == m_version &&
        m_changes_work > 0) {
        return m_changes_work;
    }
    // Without the ranking: the ranking is most of a look at a crowded sky, and a tree that
    // waits does not need it. At most as many rockets are taken as there are slots.
    const ThreatChanges& changes = changesFor(threats, false);
    if (changes.any()) {
        const auto nodes = static_cast<std::int64_t>(m_pool.used());
        const auto taken = std::min(static_cast<std::int64_t>(changes.taken.size()),
                                    static_cast<std::int64_t>(kMaxRocketSlots));
        m_changes_work = nodes * (1 + taken);
    }
    return m_changes_work;
}

void MotionTree::setThreats(const Threats& threats) {
    const ThreatChanges& changes = changesFor(threats, true);
    bool changed = false;
    m_full_look = false;
    m_seen_below = changes.seen_below;
    m_waiting = changes.waiting;
    m_look_root = m_root;
    m_look_root_generation = m_pool[m_root].generation;
    m_look_starts_min = m_starts_min;
    m_look_starts_max = m_starts_max;
    // Rockets that ended, or given up for nearer ones: free their slots (their bits are
    // cleared by the re-score).
    m_counters.rockets_evicted += popcount(changes.evicted_slots);
    m_counters.rockets_passed_over += changes.passed_over;
    for (std::size_t k = 0; k < m_rockets.size(); ++k) {
        if (((changes.ended_slots | changes.evicted_slots) & (1u << static_cast<unsigned>(k))) ==
            0) {
            continue;
        }
        RocketSlot& slot = m_rockets[k];
        m_removed.add(slot.rocket.origin, slot.end);
        m_added_slots &= ~(1u << static_cast<unsigned>(k));
        slot.active = false;
        changed = true;
    }
    if (changed) {
        refreshActive();
    }
    // New rockets within reach: take a slot and check every node against them; the others
    // wait until the tree spreads to them.
    m_counters.rockets_out_of_reach += changes.out_of_reach;
    m_threat_rockets.reset();
    if (changes.out_of_reach > 0) {
        m_threat_rockets = rocketIndexOf(threats);
    }
    m_taking.clear();
    for (const std::uint32_t rocket : changes.taken) {
        m_taking.push_back(&threats.rockets[rocket]);
    }
    changed = trackRockets(m_taking.data(), m_taking.size()) > 0 || changed;
    if (changes.cameras_moved) {
        m_cameras = threats.cameras;
        m_cameras_changed = true;
        changed = true;
    }
    updateDodging();
    if (changed) {
        rescoreAll();
    }
    ++m_version;
}

bool MotionTree::trackRocket(const RocketThreat& rocket) {
    const RocketThreat* one = &rocket;
    return trackRockets(&one, 1) == 1;
}

std::size_t MotionTree::trackRockets(const RocketThreat* const* rockets, std::size_t count) {
    std::uint32_t bits = 0;
    std::size_t taken = 0;
    for (; taken < count; ++taken) {
        auto free_slot = std::find_if(m_rockets.begin(), m_rockets.end(),
                                      [](const RocketSlot& s) { return !s.active; });
        if (free_slot == m_rockets.end()) {
            break;  // more live rockets than slots: the nearest 32 are enough to dodge
        }
        ++m_counters.rockets_tracked;
        const RocketThreat& rocket = *rockets[taken];
        free_slot->active = true;
        free_slot->rocket = rocket;
        free_slot->end = rocket.positionAt(rocket.end_time_s);
        bits |= 1u << static_cast<unsigned>(free_slot - m_rockets.begin());
    }
    if (bits == 0) {
        return 0;
    }
    refreshActive();
    m_added_slots |= bits;
    const motion::MotionLibrary& lib = *m_context.library;
    // Every node against the new rockets in one walk, siblings together (they share a start),
    // each rocket down to the nodes that start after it has ended or whose subtree it cannot
    // meet: the nodes are read once however many rockets come together.
    m_stack.clear();
    m_stack_rockets.clear();
    m_stack.push_back(m_root);
    m_stack_rockets.push_back(bits);
    while (!m_stack.empty()) {
        const TreeNode& n = m_pool[m_stack.back()];
        std::uint32_t near = m_stack_rockets.back();
        m_stack.pop_back();
        m_stack_rockets.pop_back();
        if (n.first_child == kNoNode) {
            continue;
        }
        const TreeNode& first = m_pool[n.first_child];
        const double start_s = m_root_time_s + first.t_rel_s;
        for (std::uint32_t rest = near; rest != 0; rest &= rest - 1) {
            const std::uint32_t bit = rest & (~rest + 1);
            const RocketThreat& rocket =
                m_rockets[static_cast<std::size_t>(popcount(bit - 1))].rocket;
            if (rocket.end_time_s < start_s ||
                rocketMissesSubtree(rocket, first.placement.position, start_s)) {
                near &= ~bit;
            }
        }
        if (near == 0) {
            continue;
        }
        const auto checked = static_cast<std::int64_t>(popcount(near));
        const motion::PlacementTransform start(first.placement);
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            TreeNode& child = m_pool[c];
            m_counters.rocket_checked_nodes += checked;  // a node and a rocket: one check
            if (!child.dead()) {
                const motion::Aabb bound = m_context.volumes->clipBox(
                    child.clip, start, 0, lib.clip(child.clip).frameCount());
                child.own_hits |= predictHits(child.clip, start, bound, start_s, near);
            }
            m_stack.push_back(c);
            m_stack_rockets.push_back(near);
        }
    }
    return taken;
}

bool MotionTree::rocketMissesSubtree(const RocketThreat& rocket, const glm::vec2& start,
                                     double start_s) const {
    // A clip of the subtree starting t after start_s starts within m_max_start_speed_mps * t
    // of `start` and keeps its parts within m_body_radius_m of its own start while it plays.
    // So at any time t after start_s every part is within s * (t - start_s) + r of `start`
    // (s the start speed, r the body radius), and the rocket cannot meet one if it stays
    // farther than that from `start` for all its flight from then on.
    const double from_s = std::max(start_s, rocket.launch_time_s);
    const glm::vec3 at = rocket.positionAt(from_s);
    const glm::vec2 q(at.x - start.x, at.z - start.y);
    const glm::vec2 v(rocket.velocity.x, rocket.velocity.z);
    const float speed = glm::length(v);
    const float s = m_max_start_speed_mps;
    const float reach_then = s * static_cast<float>(from_s - start_s) + m_body_radius_m;
    constexpr float kSlack = 0.01f;  // metres, against rounding
    if (speed <= 0.0f) {
        return glm::length(q) >
               reach_then + s * static_cast<float>(rocket.end_time_s - from_s) + kSlack;
    }
    const glm::vec2 u = v / speed;
    // Past `start` and outrunning the subtree: along its flight the rocket gains on every part.
    if (speed >= s && glm::dot(q, u) > reach_then + kSlack) {
        return true;
    }
    // Or its line stays beside `start`, farther than any part gets before the rocket ends.
    const float beside = std::abs(q.x * u.y - q.y * u.x);
    return beside > reach_then + s * static_cast<float>(rocket.end_time_s - from_s) + kSlack;
}

std::uint32_t MotionTree::predictHits(int clip, const motion::PlacementTransform& placement,
                                      const motion::Aabb& clip_bound, double start_s,
                                      std::uint32_t slots) const {
    const motion::MotionLibrary& lib = *m_context.library;
    const world::ClipVolumes& volumes = *m_context.volumes;
    const int frames = lib.clip(clip).frameCount();
    const double dt = 1.0 / lib.fps();
    const double end_s = start_s + (frames - 1) * dt;
    std::uint32_t hits = 0;
    for (int k = 0; k < m_active.count; ++k) {
        const int slot = m_active.slot[static_cast<std::size_t>(k)];
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        if ((slots & bit) == 0) {
            continue;
        }
        const RocketThreat& r = m_rockets[static_cast<std::size_t>(slot)].rocket;
        const double a = std::max(start_s, r.launch_time_s);
        const double b = std::min(end_s + dt, r.end_time_s);
        if (a > b || !world::segmentHitsBox(r.positionAt(a), r.positionAt(b), clip_bound)) {
            continue;
        }
        // Frame f stands for [start + f dt, start + (f + 1) dt): sweep the rocket over it.
        const int first = std::max(0, static_cast<int>(std::floor((a - start_s) / dt)));
        const int last = std::min(frames - 1, static_cast<int>(std::floor((b - start_s) / dt)));
        for (int f = first; f <= last && (hits & bit) == 0; ++f) {
            const double f0 = std::max(a, start_s + f * dt);
            const double f1 = std::min(b, start_s + (f + 1) * dt);
            const glm::vec3 p0 = r.positionAt(f0);
            const glm::vec3 p1 = r.positionAt(f1);
            if (!world::segmentHitsBox(p0, p1, volumes.frameBox(clip, f, placement))) {
                continue;
            }
            for (std::size_t part = 0; part < motion::kBodyPartCount; ++part) {
                if (world::segmentHitsBox(p0, p1, volumes.partBox(clip, f, part, placement))) {
                    hits |= bit;
                    break;
                }
            }
        }
    }
    return hits;
}

std::uint32_t MotionTree::tailHits(const TreeNode& n, TransformCache& transforms) const {
    if (!m_settings.common_horizon) {
        return 0;
    }
    const motion::MotionLibrary& lib = *m_context.library;
    const int frames = lib.clip(n.clip).frameCount();
    const double end_s = m_root_time_s + n.t_rel_s + (frames - 1) / static_cast<double>(lib.fps());
    if (m_active.latest_end_s <= end_s) {
        return 0;  // every rocket has ended by then
    }
    std::uint32_t hits = 0;
    bool have_bound = false;
    motion::Aabb bound{};
    for (int k = 0; k < m_active.count; ++k) {
        const int slot = m_active.slot[static_cast<std::size_t>(k)];
        const std::uint32_t bit = 1u << static_cast<unsigned>(slot);
        const RocketSlot& rs = m_rockets[static_cast<std::size_t>(slot)];
        if ((n.path_hits & bit) != 0) {
            continue;
        }
        const double a = std::max(end_s, rs.rocket.launch_time_s);
        const double b = rs.rocket.end_time_s;
        if (a >= b) {
            continue;
        }
        if (!have_bound) {
            bound = m_context.volumes->frameBound(n.clip, frames - 1, transforms.of(n.placement));
            have_bound = true;
        }
        if (world::segmentHitsBox(rs.rocket.positionAt(a), rs.rocket.positionAt(b), bound)) {
            hits |= bit;
        }
    }
    return hits;
}

glm::vec2 MotionTree::endPosition(const motion::PlacementTransform& start, int clip) const {
    const motion::Placement& s = m_context.library->successorPlacement(clip);
    const glm::vec3 p = start.apply({s.position.x, 0.0f, s.position.y});
    return {p.x, p.z};
}

float MotionTree::avoidAt(const glm::vec3& position) const {
    float avoid = m_active.segments.empty()
                      ? 1.0f
                      : m_active.segments.minRate(position, m_settings.alert_range_m);
    for (const CameraThreat& camera : m_cameras) {
        avoid = std::min(
            avoid, userAvoidRate(camera.position, camera.view, position, m_settings.alert_range_m));
    }
    return avoid;
}

float MotionTree::scoreNode(NodeIndex index, const glm::vec2& end_position, float avoid) {
    const motion::MotionLibrary& lib = *m_context.library;
    TreeNode& n = m_pool[index];
    const TreeNode& p = m_pool[n.parent];
    const NodeIndex root = m_root;
    const bool parent_is_root = n.parent == root;
    const float parent_m_path = parent_is_root ? 1.0f : p.m_path;
    const float parent_min_avoid = parent_is_root ? 1.0f : p.min_avoid;
    const std::uint32_t parent_hits = parent_is_root ? 0u : p.path_hits;

    // With a command, the way the node makes from the origin (metres). Without one the avatar
    // is told to stay: a node that keeps it within still_radius of the root scores 1, one that
    // takes it away idle_match.
    const float position =
        m_command ? positionMatch(*m_command, m_origin, end_position)
        : glm::distance(m_pool[root].placement.position, end_position) <= m_settings.still_radius_m
            ? 1.0f
            : m_settings.idle_match;
    float mu = lib.clip(n.clip).preference * ((n.flags & TreeNode::kFoundTransition) != 0
                                                  ? m_settings.found_transition_preference
                                                  : 1.0f);
    if (m_loop.first != 0) {
        const int source = m_context.graph ? m_context.graph->piece(n.clip).clip : n.clip;
        if (source == m_loop.first || source == m_loop.second) {
            mu *= m_settings.loop_preference;
        }
    }

    n.avoid = avoid;
    n.min_avoid = std::min(parent_min_avoid, avoid);
    n.path_hits = parent_hits | n.own_hits;
    n.health =
        m_root_health - m_settings.damage_per_hit * static_cast<float>(popcount(n.path_hits));
    // M_path (7.4 and 7.11 at once, a piloted avatar under fire is steered by both): the
    // preferences and avoid rates along the path. The way made by a commanded node enters its
    // own priority; the idle match is a factor of the path (each clip that moves an avatar
    // nobody steers takes it further from staying put).
    const float path_position = m_command ? 1.0f : position;
    const float own_position = m_command ? position : 1.0f;
    n.m_path = parent_m_path * path_position * avoid * mu;

    if (n.dead()) {
        n.priority = 0.0f;
        return 0.0f;
    }
    const float w_expand = n.m_path * own_position * temporalFactor(n) *
                           bloodFactor(m_settings.mu_blood, m_root_health, n.health);
    // Figure 6.6's term: W_expand, except while following a command, when it is the way this
    // node adds to its path's (negative when it walks back), weighted by the path's
    // preferences; summed along a path that is the way the path has made where it ends. Its
    // parent's way is the way at this node's start. W_expand still orders the expansion.
    n.priority = following() ? n.m_path * wayGained(own_position, n.placement.position) : w_expand;
    return w_expand;
}

float MotionTree::wayGained(float way_at_end, const glm::vec2& start_position) const {
    return way_at_end - positionMatch(*m_command, m_origin, start_position);
}

float MotionTree::temporalFactor(const TreeNode& n) const {
    switch (m_settings.strategy(dodging())) {
        case Strategy::GoalOnly:
            return 1.0f;
        case Strategy::BreadthFirst:  // expands by depth (expansionKey), scores as goal+aging
        case Strategy::GoalAging:
        case Strategy::GoalDepthAging:
            return agingFactor(m_settings.muAging(following()), n.t_rel_s, 0.0);
        case Strategy::GoalDepth:
            return depthFactor(m_settings.mu_depth, n.t_rel_s, 0.0);
    }
    return 1.0f;
}

float MotionTree::expansionKey(const TreeNode& n, float w_expand) const {
    if (m_settings.strategy(dodging()) == Strategy::BreadthFirst) {
        return -static_cast<float>(n.depth);
    }
    if (n.dead() || !m_command) {
        return w_expand;
    }
    // A node that makes no way is expanded as if it had made a little (kNoWayExpansionM); with
    // exits inside clips, so is one that makes less: a start from standing makes centimetres
    // in its first piece, and would otherwise wait behind every piece that stands still.
    const float little = kNoWayExpansionM * n.m_path * temporalFactor(n) *
                         bloodFactor(m_settings.mu_blood, m_root_health, n.health);
    if (w_expand > 0.0f && !m_exits) {
        return w_expand;
    }
    return std::max(w_expand, little);
}

void MotionTree::pushFrontier(NodeIndex index, float w_expand) {
    const TreeNode& n = m_pool[index];
    m_frontier.push({expansionKey(n, w_expand), m_sequence++, index, n.generation});
}

void MotionTree::rescoreAll() {
    ++m_counters.rescores;
    const std::uint32_t active = m_active.mask;
    // The avoid rates: again from scratch when a camera moved; else each node's own, lowered by
    // the rockets tracked since, unless a rocket that ended was the least (then from scratch).
    RocketSegments added;
    for (int k = 0; k < m_active.count; ++k) {
        const int slot = m_active.slot[static_cast<std::size_t>(k)];
        if ((m_added_slots & (1u << static_cast<unsigned>(slot))) != 0) {
            const RocketSlot& rs = m_rockets[static_cast<std::size_t>(slot)];
            added.add(rs.rocket.origin, rs.end);
        }
    }
    const bool from_scratch = m_cameras_changed;
    const float d_max = m_settings.alert_range_m;
    const auto avoidOf = [&](const TreeNode& n, const glm::vec2& end) {
        const glm::vec3 position = avoidPoint(end);
        if (from_scratch) {
            return avoidAt(position);
        }
        const float avoid = n.avoid;
        if (!m_removed.empty() && avoid < 1.0f && m_removed.minRate(position, d_max) <= avoid) {
            return avoidAt(position);  // a rocket that ended was the least
        }
        return added.empty() ? avoid : std::min(avoid, added.minRate(position, d_max));
    };
    m_frontier.clear();
    TreeNode& root = m_pool[m_root];
    root.health = m_root_health;
    // The walk below also re-derives the box of node starts (it shrinks after a commit).
    m_starts_min = m_starts_max = root.placement.position;
    if (expandable(root)) {
        m_frontier.append(
            {expansionKey(root, root.priority), m_sequence++, m_root, root.generation});
    }
    // Pre-order from the root: a node's children are scored together (they share a start)
    // when it is visited, so a parent is always scored before its children; the frontier
    // takes nodes in visiting order, each with the W_expand it was scored.
    m_walk.clear();
    m_walk.push_back({m_root, root.priority});
    while (!m_walk.empty()) {
        const auto [i, w_expand] = m_walk.back();
        m_walk.pop_back();
        TreeNode& n = m_pool[i];
        if (i != m_root) {
            includeStart(n.placement.position);
            if (expandable(n)) {
                m_frontier.append({expansionKey(n, w_expand), m_sequence++, i, n.generation});
            }
        }
        if (n.first_child == kNoNode) {
            continue;
        }
        const motion::PlacementTransform start(m_pool[n.first_child].placement);
        for (NodeIndex c = n.first_child; c != kNoNode; c = m_pool[c].next_sibling) {
            TreeNode& child = m_pool[c];
            child.own_hits &= active;
            const glm::vec2 end = endPosition(start, child.clip);
            m_walk.push_back({c, scoreNode(c, end, avoidOf(child, end))});
            ++m_counters.rescored_nodes;
        }
    }
    m_frontier.build();
    m_added_slots = 0;
    m_removed.clear();
    m_cameras_changed = false;
}

std::size_t MotionTree::successorsOf(const TreeNode& n) const {
    const std::size_t all = m_context.library->clip(n.clip).next.size();
    if (m_context.graph == nullptr) {
        return all;
    }
    const float t_rel = n.t_rel_s + static_cast<float>(m_context.library->advanceSeconds(n.clip));
    const bool near_root = m_warps ? m_warps_now && n.depth + 1 <= m_settings.warp_depth
                                   : t_rel < m_settings.exits_horizon_s;
    return near_root ? all : static_cast<std::size_t>(m_context.graph->coreSuccessors(n.clip));
}

void MotionTree::expand(NodeIndex index, std::size_t from, bool core_only) {
    const motion::MotionLibrary& lib = *m_context.library;
    const world::ClipVolumes& volumes = *m_context.volumes;
    TreeNode& n = m_pool[index];
    const motion::Clip& clip = lib.clip(n.clip);
    const std::size_t successors =
        core_only && m_context.graph != nullptr
            ? static_cast<std::size_t>(m_context.graph->coreSuccessors(n.clip))
            : successorsOf(n);
    if (m_warps && successors < clip.next.size()) {
        n.flags |= TreeNode::kCoreOnly;
    } else {
        n.flags &= static_cast<std::uint8_t>(~TreeNode::kCoreOnly);
    }
    m_pool.prefetchNext(successors - from);
    const motion::Placement next_placement = n.placement.compose(lib.successorPlacement(n.clip));
    const motion::PlacementTransform start(next_placement);  // shared by every successor
    const float t_rel = n.t_rel_s + static_cast<float>(lib.advanceSeconds(n.clip));
    const double start_s = m_root_time_s + t_rel;
    includeStart(next_placement.position);
    // One broadphase query for all successors, over the union of their bounds.
    m_bounds.clear();
    motion::Aabb region = motion::Aabb::empty();
    for (std::size_t k = from; k < successors; ++k) {
        const int next = clip.next[k];
        m_bounds.push_back(volumes.clipBox(next, start, 0, lib.clip(next).frameCount()));
        region.merge(m_bounds.back());
    }
    m_near.gather(*m_context.scene, region);
    // Nothing near and inside the field: no successor can collide.
    const bool all_clear = m_near.statics().empty() && m_near.movers().empty() &&
                           m_context.scene->bounds().contains(region);
    double longest_s = 0.0;
    int most_frames = 0;
    for (std::size_t k = from; k < successors; ++k) {
        longest_s = std::max(longest_s, lib.advanceSeconds(clip.next[k]));
        most_frames = std::max(most_frames, lib.clip(clip.next[k]).frameCount());
    }
    // The rockets that may hit a successor: still flying when the successors start, and
    // passing through the box of them all while the longest plays (each successor's own test,
    // predictHits, looks at a part of that flight against a part of that box).
    std::uint32_t rockets = 0;
    const double played_until_s = start_s + most_frames / static_cast<double>(lib.fps());
    for (int k = 0; k < m_active.count; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        if (m_active.end_time_s[i] < start_s) {
            continue;
        }
        const RocketThreat& r = m_rockets[static_cast<std::size_t>(m_active.slot[i])].rocket;
        const double a = std::max(start_s, r.launch_time_s);
        const double b = std::min(played_until_s, r.end_time_s);
        if (a <= b && world::segmentHitsBox(r.positionAt(a), r.positionAt(b), region)) {
            rockets |= 1u << static_cast<unsigned>(m_active.slot[i]);
        }
    }
    gatherNeighbours(region, start_s, longest_s);
    NodeIndex last_child = n.first_child;
    while (last_child != kNoNode && m_pool[last_child].next_sibling != kNoNode) {
        last_child = m_pool[last_child].next_sibling;
    }
    for (std::size_t k = from; k < successors; ++k) {
        const int next = clip.next[k];
        const NodeIndex ci = m_pool.allocate();
        TreeNode& c = m_pool[ci];
        c.parent = index;
        c.clip = static_cast<std::uint16_t>(next);
        c.depth = static_cast<std::uint16_t>(n.depth + 1);
        c.t_rel_s = t_rel;
        c.placement = next_placement;
        if (m_context.graph != nullptr &&
            k >= static_cast<std::size_t>(m_context.graph->coreSuccessors(n.clip))) {
            c.flags |= TreeNode::kFoundTransition;
        }
        const int frames = lib.clip(next).frameCount();
        std::optional<int> hit = all_clear
                                     ? std::nullopt
                                     : world::firstCollidingFrame(*m_context.scene, volumes, m_near,
                                                                  next, start, start_s, 0, frames);
        if (!hit && !m_neighbours.empty()) {
            hit = firstAvatarContact(next, start, m_bounds[k - from], start_s);
        }
        if (hit) {
            c.flags |= TreeNode::kCollided;
            c.collision_frame = static_cast<std::uint8_t>(std::min(*hit, 255));
        } else if (rockets != 0) {
            c.own_hits = predictHits(next, start, m_bounds[k - from], start_s, rockets);
        }
        if (last_child == kNoNode) {
            n.first_child = ci;
        } else {
            m_pool[last_child].next_sibling = ci;
        }
        last_child = ci;
        const glm::vec2 end = endPosition(start, next);
        const float w_expand = scoreNode(ci, end, avoidAt(avoidPoint(end)));
        if (expandable(c)) {
            pushFrontier(ci, w_expand);
        }
    }
    n.flags |= TreeNode::kExpanded;
    propagateDoom(index);
}

void MotionTree::recheckNodes(const std::vector<world::AvatarHandle>* moved) {
    if (!m_settings.avoid_avatars || m_context.forecast == nullptr ||
        m_context.avatars == nullptr || (moved != nullptr && moved->empty())) {
        return;
    }
    const world::ClipVolumes& volumes = *m_context.volumes;
    const motion::MotionLibrary& lib = *m_context.library;
    const double horizon_s = m_context.forecast->time() + m_context.forecast->horizon();
    // Every node checked starts within the box of the nodes' starts, and its parts stay
    // within a clip's reach of its start.
    const float margin = m_body_reach_m;
    const motion::Aabb region{{m_starts_min.x - margin, -1e30f, m_starts_min.y - margin},
                              {m_starts_max.x + margin, 1e30f, m_starts_max.y + margin}};
    gatherNeighbours(region, m_root_time_s, horizon_s - m_root_time_s, moved);
    if (m_neighbours.empty()) {
        return;
    }
    std::vector<NodeIndex>& parents = m_recheck_parents;  // of nodes that collide now
    std::vector<NodeIndex>& walk = m_recheck_walk;
    parents.clear();
    walk.assign(1, m_root);
    while (!walk.empty()) {
        const NodeIndex i = walk.back();
        walk.pop_back();
        const NodeIndex first = m_pool[i].first_child;
        if (first == kNoNode) {
            continue;
        }
        const double start_s = m_root_time_s + m_pool[first].t_rel_s;
        if (start_s > horizon_s) {
            continue;  // its children start beyond the horizon: nothing of them is checked
        }
        const motion::PlacementTransform start(m_pool[first].placement);
        for (NodeIndex c = first; c != kNoNode; c = m_pool[c].next_sibling) {
            TreeNode& child = m_pool[c];
            if (child.dead()) {
                continue;
            }
            ++m_counters.avatar_rechecks;
            const motion::Aabb clip_box =
                volumes.clipBound(child.clip, start, 0, lib.clip(child.clip).frameCount());
            if (const std::optional<int> hit =
                    firstAvatarContact(child.clip, start, clip_box, start_s)) {
                ++m_counters.avatar_contacts;
                child.flags |= TreeNode::kCollided;
                child.collision_frame = static_cast<std::uint8_t>(std::min(*hit, 255));
                freeChildren(c);
                parents.push_back(i);
                continue;
            }
            walk.push_back(c);
        }
    }
    if (!parents.empty()) {
        for (const NodeIndex p : parents) {
            propagateDoom(p);
        }
        rescoreAll();
    }
}

void MotionTree::gatherNeighbours(const motion::Aabb& region, double start_s, double duration_s,
                                  const std::vector<world::AvatarHandle>* only) {
    m_neighbours.clear();
    m_neighbour_bounds.clear();
    m_neighbour_until.clear();
    if (!m_settings.avoid_avatars || m_context.forecast == nullptr ||
        m_context.avatars == nullptr) {
        return;
    }
    const world::AvatarGrid& grid = *m_context.avatars;
    const world::AvatarForecast& forecast = *m_context.forecast;
    const double until_s = std::min(start_s + duration_s, forecast.time() + forecast.horizon());
    if (start_s > until_s) {
        return;
    }
    // A neighbour's parts stay within the forecast's reach of where it stands: only those
    // standing that near the region can meet it, and only those whose box over the span does.
    const glm::vec2 center{0.5f * (region.min.x + region.max.x),
                           0.5f * (region.min.z + region.max.z)};
    const glm::vec2 half{0.5f * (region.max.x - region.min.x),
                         0.5f * (region.max.z - region.min.z)};
    grid.forEachNear(
        center, std::sqrt(glm::dot(half, half)) + forecast.reach(), [&](std::size_t i) {
            const world::AvatarHandle other = grid.avatar(i);
            // (A crowd that commits in step moves hundreds in one tick: searched, not scanned;
            // and before the neighbour's box is taken, which costs more.)
            if (other == m_self ||
                (only != nullptr && !std::binary_search(only->begin(), only->end(), other))) {
                return;
            }
            const double held_s = yieldsTo(other) ? std::numeric_limits<double>::infinity()
                                                  : forecast.committedUntil(i);
            const motion::Aabb bound =
                forecast.bound(i, std::min(start_s, held_s), std::min(until_s, held_s));
            if (bound.overlaps(region)) {
                m_neighbours.push_back(static_cast<std::uint32_t>(i));
                m_neighbour_bounds.push_back(bound);
                m_neighbour_until.push_back(held_s);
            }
        });
}

std::optional<int> MotionTree::firstAvatarContact(int clip,
                                                  const motion::PlacementTransform& placement,
                                                  const motion::Aabb& clip_box, double start_s) {
    m_meeting.clear();
    for (std::size_t k = 0; k < m_neighbours.size(); ++k) {
        if (m_neighbour_bounds[k].overlaps(clip_box)) {
            m_meeting.push_back(static_cast<std::uint32_t>(k));
        }
    }
    if (m_meeting.empty()) {
        return std::nullopt;
    }
    const motion::MotionLibrary& lib = *m_context.library;
    const world::ClipVolumes& volumes = *m_context.volumes;
    const world::AvatarForecast& forecast = *m_context.forecast;
    const int frames = lib.clip(clip).frameCount();
    const double dt = 1.0 / lib.fps();
    const double horizon_s = forecast.time() + forecast.horizon();
    motion::PartBoxes mine;
    motion::PartBoxes other;
    for (int f = 0; f < frames; ++f) {
        const double t = start_s + f * dt;
        if (t > horizon_s) {
            break;
        }
        const motion::Aabb frame_box = volumes.frameBox(clip, f, placement);
        bool have_mine = false;  // this frame's part boxes, placed once for every neighbour
        for (const std::uint32_t k : m_meeting) {
            // The neighbour's frame box first; its 16 part boxes only where that box meets.
            const world::AvatarForecast::Sample s =
                forecast.at(m_neighbours[k], std::min(t, m_neighbour_until[k]));
            if (s.clip == 0 ||
                !frame_box.overlaps(volumes.frameBox(s.clip, s.frame, *s.placement))) {
                continue;
            }
            if (!have_mine) {
                volumes.partBoxes(clip, f, placement, mine);
                have_mine = true;
            }
            volumes.partBoxes(s.clip, s.frame, *s.placement, other);
            for (const motion::Aabb& a : mine) {
                for (const motion::Aabb& b : other) {
                    if (a.overlaps(b)) {
                        return f;
                    }
                }
            }
        }
    }
    return std::nullopt;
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
    bool pruned = false;
    while (!m_frontier.empty() && budget.allowsAnother()) {
        const FrontierEntry top = m_frontier.top();
        const TreeNode& n = m_pool[top.index];
        if (n.generation != top.generation || !expandable(n)) {
            m_frontier.pop();
            continue;
        }
        if (m_pool.available() < successorsOf(n)) {
            ++m_counters.pool_full;
            if (!m_settings.prune_when_full || !m_exits || pruned) {
                break;
            }
            // Start again from the root's children, scored as things stand now.
            pruneBelowRootChildren();
            ++m_counters.full_prunes;
            rescoreAll();
            pruned = true;
            continue;
        }
        m_frontier.pop();
        if (n.expanded()) {
            // Grown deep into the clips as recorded, and near the root now: its warps.
            ++m_counters.widened_nodes;
            expand(top.index, static_cast<std::size_t>(m_context.graph->coreSuccessors(n.clip)));
        } else {
            expand(top.index);
        }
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
    ++m_version;
    return done;
}

void MotionTree::trackRocketsNowInReach() {
    if (!m_threat_rockets) {
        return;
    }
    // Every live rocket of the last setThreats near the box and not tracked now: those it left
    // out, and those it passed over. Those it cannot take (slots full) wait for the next look.
    bool changed = false;
    m_waiting.clear();
    m_look_starts_min = m_starts_min;
    m_look_starts_max = m_starts_max;
    rocketsNear(*m_threat_rockets);
    for (const std::uint32_t i : m_rockets_near) {
        const RocketThreat& rocket = m_threat_rockets->rockets()[i];
        const auto end = m_active.id.begin() + m_active.count;
        if (std::find(m_active.id.begin(), end, rocket.id) == end && withinReach(rocket)) {
            if (trackRocket(rocket)) {
                changed = true;
            } else {
                m_waiting.push_back(rocket.id);
            }
        }
    }
    if (changed) {
        updateDodging();
        rescoreAll();
    }
}

void MotionTree::freeChildren(NodeIndex index) {
    NodeIndex g = m_pool[index].first_child;
    while (g != kNoNode) {
        const NodeIndex next = m_pool[g].next_sibling;
        freeSubtree(g);
        g = next;
    }
    m_pool[index].first_child = kNoNode;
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
        ++m_counters.freed_nodes;
    }
}

}  // namespace feint::planner
