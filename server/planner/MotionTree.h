#pragma once

#include "motion/ForwardKinematics.h"
#include "motion/MotionSegment.h"
#include "planner/Frontier.h"
#include "planner/NodePool.h"
#include "planner/PlanBudget.h"
#include "planner/PlannerContext.h"
#include "planner/PlannerSettings.h"
#include "planner/RocketIndex.h"
#include "planner/RocketSegments.h"
#include "planner/Threats.h"
#include "planner/TreeChoice.h"
#include "planner/TreeCounters.h"
#include "world/NearbyObstacles.h"
#include "world/WorldEvent.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace feint::planner {

/// One avatar's feasible motion tree (thesis §1): the root is the clip being played, each node
/// a clip instance that the motion graph allows after its parent. `grow` expands the frontier
/// node of highest priority until the budget is spent; `commit`, called when the playing clip
/// reaches its blend window, picks the root child by the analysis, frees the other subtrees and
/// keeps everything under the chosen child.
///
/// What is re-checked when (see server/planner/README.md):
/// - static and moving obstacles: checked once, when a node is created, at each frame's time;
///   both are fixed functions of time, so the result never goes stale;
/// - rockets: a node's predicted hits are computed at creation against the live rockets, and
///   when a rocket appears every node is checked against it (cheaply rejected by the clip's
///   bound); when a rocket ends its slot is cleared from every node;
/// - command, health, rockets, cameras, and every commit change scores: the tree is re-scored
///   top-down and its frontier rebuilt at once, so no expansion or commit uses a stale score. A
///   node's avoid rate (a minimum over the threats) is kept through a re-score: a new rocket can
///   only lower it, and one that ended changes it only where it was the least.
class MotionTree {
  public:
    MotionTree(const PlannerContext& context, const PlannerSettings& settings);

    /// Starts over from the clip being played now.
    void reset(const motion::MotionSegment& playing, float health);
    /// Starts over from another clip than the one it committed last, which the simulation
    /// played instead (sim::Simulation's reservations): the health, the command and the
    /// counters are kept; rockets are looked at again at the next setThreats.
    void restart(const motion::MotionSegment& playing);

    /// The commanded direction on the ground (world x, z; normalised here), or none.
    void setCommand(std::optional<glm::vec2> direction);
    /// Whether warps are tried now (a warps graph only): the simulation allows them while the
    /// tree's budget affords them (PlannerSettings::warp_min_expansions_per_s).
    void allowWarps(bool allowed) { m_warps_now = m_warps && allowed; }
    /// The threats now; rockets are matched by id to what the tree already knows. A rocket the
    /// tree does not track yet is taken only if its flight (from launch to its predicted end)
    /// passes within `reachMarginM()` of the ground box around every node's start: no body part
    /// of any node can come closer, so it could neither hit a node nor lower an avoid rate, and
    /// leaving it out changes no score. Rockets left out are looked at again here on every call
    /// and at the end of `grow` whenever the tree spread, so no commit misses one; a tracked
    /// rocket is kept until it ends.
    void setThreats(const Threats& threats);
    /// What setThreats(threats) would cost now, in tree nodes walked: the tree once for every
    /// rocket it would take (each node checked against it) and once more for the re-score, if
    /// anything changed (a rocket ended or is taken, a camera moved); 0 when nothing did. A
    /// crowd's tick spreads this work (sim::Simulation): a tree whose threats are not updated
    /// in a tick does not grow in it either. A tree left waiting is asked again every tick:
    /// unchanged since a look of threats with a serial that found work, it answers that look's
    /// work without looking again (what it found is still to take, with whatever was launched
    /// since), and setThreats looks then.
    std::int64_t threatWork(const Threats& threats) const;
    /// Metres around a node's start (on the ground) within which its body parts and its
    /// position for the avoid rates lie, plus alert_range_m: the largest distance of any frame's
    /// ground from frame 0, plus the largest horizontal extent of a clip's bound, plus D_max.
    float reachMarginM() const { return m_margin_m; }
    /// The avatar's health now (after a hit).
    void setHealth(float health);
    /// The avatar loops between two opposite source clips under its command (sim::DitherWatch):
    /// until the command changes, every node of either clip has its mu multiplied by
    /// loop_preference, so the tree takes a third way (counted in TreeCounters::loops_broken).
    void breakLoop(int source_a, int source_b);
    /// The avatar this tree plans for: not an obstacle to itself (PlannerSettings::avoid_avatars).
    void setSelf(world::AvatarHandle self) { m_self = self; }
    /// Avatars that committed new motion since the last call, sorted (Handle's <), each once
    /// (PlannerSettings::avoid_avatars): the nodes within the avoidance horizon are checked again
    /// against those of them near enough; a node that now meets one collides (its subtree is freed)
    /// and the tree is re-scored. A node is checked against a neighbour's motion when it is
    /// created, so only a commit made since can make it stale (or frames then beyond the horizon:
    /// see commit()).
    void recheckAvatars(const std::vector<world::AvatarHandle>& moved) { recheckNodes(&moved); }
    /// Whether a threat steers its choices now (a rocket within reach, or a camera), not its
    /// command alone.
    bool dodging() const;

    /// At most this many nodes in the tree from now on (the pool's capacity at most): a tree's
    /// memory follows the budget its avatar receives. A tree over it keeps its nodes and grows
    /// again once commits have freed enough.
    void setNodeLimit(std::size_t nodes) { m_pool.setLimit(nodes); }
    /// Expands frontier nodes while the budget allows. Returns the number of expansions.
    std::int64_t grow(PlanBudget& budget);

    /// Chooses the next clip, re-roots the tree on it and returns it as the segment to play.
    motion::MotionSegment commit();

    /// The segment being played (the root).
    motion::MotionSegment playing() const;
    /// When the playing clip reaches its blend window: commit then (seconds).
    double commitTime() const;

    const TreeCounters& counters() const { return m_counters; }
    const NodePool& pool() const { return m_pool; }
    NodeIndex root() const { return m_root; }
    double rootTime() const { return m_root_time_s; }
    std::size_t nodeCount() const { return m_pool.used(); }
    const PlannerSettings& settings() const { return m_settings; }
    /// The root child that commit() would choose now (kNoNode if the root has no child), with
    /// the analysis' values of every node.
    TreeChoice chooseChild() const;
    /// The nodes of the path commit() favours, from the root's child down (for the overlay).
    std::vector<NodeIndex> bestPath() const;

  private:
    struct RocketSlot {
        bool active = false;
        RocketThreat rocket;
        glm::vec3 end{0.0f};  ///< where it ends (its predicted end), for the avoid rate
    };
    static constexpr int kMaxRocketSlots = 32;
    /// The placement transform of the last placement asked for (siblings share a start, so a
    /// walk meets the same one several times in a row).
    class TransformCache {
      public:
        const motion::PlacementTransform& of(const motion::Placement& placement);

      private:
        motion::Placement m_placement;
        std::optional<motion::PlacementTransform> m_transform;
    };
    /// The active slots packed for the hot loops (rebuilt whenever a slot changes): their
    /// flight segments for the avoid rate and their ends for the hit prediction.
    struct ActiveRockets {
        int count = 0;
        std::uint32_t mask = 0;  ///< bits of the active slots
        std::array<int, kMaxRocketSlots> slot{};
        std::array<std::uint32_t, kMaxRocketSlots> id{};  ///< the rockets' ids, as `slot`
        RocketSegments segments;                          ///< in the order of `slot`
        std::array<double, kMaxRocketSlots> end_time_s{};
        double latest_end_s = -1e300;  ///< the latest predicted end of any active rocket
    };

    /// Whether a rocket's flight from launch to its predicted end comes within reach.
    bool withinReach(const RocketThreat& rocket) const;
    /// Into m_rockets_near: the positions in the index of the rockets that may be within reach (a
    /// superset; all of them when threats are not filtered by reach), in increasing order.
    void rocketsNear(const RocketIndex& index) const;
    /// The same for the rockets with an id at or above `id` only (launched since a look), in
    /// increasing id order.
    void rocketsNearFrom(const RocketIndex& index, std::uint32_t id) const;
    /// Takes a slot for a rocket and checks every node against it; false when no slot is free.
    bool trackRocket(const RocketThreat& rocket);
    /// The same for `count` rockets in one walk of the tree: each takes a slot in turn while
    /// one is free. How many were taken (the first ones).
    std::size_t trackRockets(const RocketThreat* const* rockets, std::size_t count);
    /// Whether no clip of a subtree whose first clips start at `start` (ground) at `start_s`
    /// can meet the rocket: the rocket is past it and outruns it, or it flies by too far for
    /// the subtree to reach its line before it ends.
    bool rocketMissesSubtree(const RocketThreat& rocket, const glm::vec2& start,
                             double start_s) const;
    void includeStart(const glm::vec2& position);
    /// What setThreats would change: the slots of rockets that ended, the rockets it would take
    /// (within reach, not tracked yet) and whether a camera moved noticeably.
    struct ThreatChanges {
        std::uint32_t ended_slots = 0;
        /// Slots given up for nearer rockets: more live rockets within reach than slots, the
        /// tree tracks the kMaxRocketSlots whose flights come nearest its root.
        std::uint32_t evicted_slots = 0;
        std::vector<std::uint32_t> taken;  ///< positions in Threats::rockets
        std::int64_t out_of_reach = 0;     ///< live rockets neither tracked nor taken
        std::int64_t passed_over = 0;      ///< within reach, but farther than every tracked one
        /// Ids of the rockets within reach left untracked by these changes (passed over or
        /// given up): the next look takes them again.
        std::vector<std::uint32_t> waiting;
        std::uint32_t seen_below = 0;  ///< every rocket with a lower id has been looked at
        bool unranked = false;         ///< the ranking was left out: see threatChanges
        bool cameras_moved = false;
        bool any() const {
            return ended_slots != 0 || evicted_slots != 0 || !taken.empty() || cameras_moved;
        }
    };
    /// How near a rocket's flight (launch to predicted end) comes to the root's start (metres).
    float approach(const RocketThreat& rocket) const;
    /// With `rank` false, more rockets within reach than slots free are left unranked: taken
    /// holds them all (`unranked`), and nothing is evicted.
    void threatChanges(const Threats& threats, ThreatChanges& out, bool rank) const;
    /// The ranking threatChanges leaves out when not asked for it (`unranked`): the nearest
    /// of the tracked and taken rockets keep or take the slots, the others wait.
    void rankTaken(const Threats& threats, ThreatChanges& changes) const;
    /// threatChanges(threats), worked out once while the tree stays as it is for threats that
    /// carry a serial: threatWork and then setThreats of one tick's threats cost one look (and
    /// a ranking, when setThreats needs one that threatWork did without).
    const ThreatChanges& changesFor(const Threats& threats, bool rank) const;
    /// Tracks the rockets left out by setThreats that the spread tree now reaches.
    void trackRocketsNowInReach();
    void updateDodging();
    /// Rebuilds m_active from the slots.
    void refreshActive();
    bool expandable(const TreeNode& n) const;
    /// How many of a node's successors (the first ones of its clip's `next`) it expands into:
    /// all, or only the core ones beyond PlannerSettings::exits_horizon_s of an exits graph's
    /// pieces, or beyond warp_depth (or while warps are not allowed) of a warps graph.
    std::size_t successorsOf(const TreeNode& n) const;
    /// Instantiates a node's successors from the `from`-th on (all of them: 0), appended to
    /// the children it has; with `core_only`, not the warped ones (it may widen later).
    void expand(NodeIndex index, std::size_t from = 0, bool core_only = false);
    /// With a warps graph: a node expanded deep, into the clips as recorded only, that commits
    /// have brought within PlannerSettings::warp_depth of the root. It is expandable again,
    /// into its warped successors, in its turn and within the budget like any other (most of a
    /// tree was grown before the commits that bring it near the root).
    bool widenable(const TreeNode& n) const;
    void propagateDoom(NodeIndex index);
    /// The neighbours (other avatars, by their index in the context's grid and forecast) whose
    /// committed motion may meet `region` over [start_s, start_s + duration_s], into
    /// m_neighbours with the box holding their parts then; none when avoidance is off or the
    /// span lies beyond its horizon; only those in `only` (sorted) when given.
    void gatherNeighbours(const motion::Aabb& region, double start_s, double duration_s,
                          const std::vector<world::AvatarHandle>* only = nullptr);
    /// Checks every node starting within the horizon, at any depth, against the neighbours
    /// (only those in `moved` when given) as the forecast has them now; a node that meets one
    /// collides and loses its subtree, and the tree is re-scored.
    void recheckNodes(const std::vector<world::AvatarHandle>* moved);
    /// The root child to commit instead of `chosen` if its clip and the way to rest from there
    /// meet a neighbour's reservation: the next best clear one, else the first clip of the
    /// root's own way to rest (PlannerSettings::avoid_avatars_reserve).
    NodeIndex clearOfReservations(NodeIndex chosen);
    /// Whether this avatar yields to `other` (PlannerSettings::avoid_avatars_by_priority).
    bool yieldsTo(world::AvatarHandle other) const {
        return m_reserve || !m_settings.avoid_avatars_by_priority || other.index < m_self.index;
    }
    /// The first frame of a clip instance at which a part box overlaps a gathered neighbour's
    /// (at that frame's time), within the avoidance horizon; nullopt when clear. `clip_box`
    /// holds the instance's every part box.
    std::optional<int> firstAvatarContact(int clip, const motion::PlacementTransform& placement,
                                          const motion::Aabb& clip_box, double start_s);
    /// Scores a node whose R_Avoid (eq. 7.9) is `avoid`; `end_position` is where its clip
    /// takes the avatar (its successor placement's position, computed by the caller once for
    /// all siblings' shared start). Returns its W_expand (7.6 / 7.14), the frontier's order.
    float scoreNode(NodeIndex index, const glm::vec2& end_position, float avoid);
    /// R_Avoid (eq. 7.9) at a node's position: every tracked rocket and camera.
    float avoidAt(const glm::vec3& position) const;
    /// A node position for the avoid rates (at body height).
    glm::vec3 avoidPoint(const glm::vec2& ground) const {
        return {ground.x, m_settings.body_height_m, ground.y};
    }
    /// Where a clip started at a prepared placement takes the avatar.
    glm::vec2 endPosition(const motion::PlacementTransform& start, int clip) const;
    /// Rockets (slot bits) that would still hit a leaf if the avatar held its last pose from
    /// the leaf's end until each rocket's predicted end (the common horizon of the analysis).
    std::uint32_t tailHits(const TreeNode& n, TransformCache& transforms) const;
    /// Rockets (slot bits among `slots`) predicted to hit a clip instance: each rocket's path
    /// over every frame it flies through is swept against the frame's bound, then its 16 part
    /// boxes. `clip_bound` is the instance's whole-clip bound.
    std::uint32_t predictHits(int clip, const motion::PlacementTransform& placement,
                              const motion::Aabb& clip_bound, double start_s,
                              std::uint32_t slots) const;
    void rescoreAll();
    /// A command and no threat: the command's horizon and aging apply.
    bool following() const { return m_command.has_value() && !dodging(); }
    /// The strategy's temporal term: M_aging (7.5), M_depth (7.12) or 1.
    float temporalFactor(const TreeNode& n) const;
    /// The way a node whose clip ends `way_at_end` metres along the command (M_position)
    /// gains over its start: its share of its path's way (following a command).
    float wayGained(float way_at_end, const glm::vec2& start_position) const;
    /// The frontier's key from a node's W_expand (7.6 / 7.14), or for breadth-first the negated
    /// depth.
    float expansionKey(const TreeNode& n, float w_expand) const;
    void pushFrontier(NodeIndex index, float w_expand);
    void freeSubtree(NodeIndex index);
    /// Frees every subtree below a node (the node stays, with no children).
    void freeChildren(NodeIndex index);
    void pruneBelowRootChildren();
    /// Fills the analysis' values of every node (post-order: children before parents).
    void evaluate(TreeChoice& out) const;

    PlannerContext m_context;
    PlannerSettings m_settings;
    NodePool m_pool;
    NodeIndex m_root = kNoNode;
    double m_root_time_s = 0.0;
    float m_root_health = 0.0f;
    /// Where the root's clip ends: the first place a choice can change, from which M_position
    /// measures the way a node makes.
    glm::vec2 m_origin{0.0f};
    float m_margin_m = 0.0f;      ///< see reachMarginM()
    float m_body_reach_m = 0.0f;  ///< the margin without alert_range_m: a clip's parts' reach
    /// How far a clip's parts come from its start at most (metres, on the ground, any yaw).
    float m_body_radius_m = 0.0f;
    /// The fastest a chain of clips moves its starts over the ground: the most any clip moves
    /// its successors' start, per second of its advance (metres per second).
    float m_max_start_speed_mps = 0.0f;
    bool m_exits = false;          ///< the library holds the pieces of an exits graph
    bool m_warps = false;          ///< the library holds a warps graph's variants
    bool m_warps_now = false;      ///< and the budget affords them (allowWarps)
    glm::vec2 m_starts_min{0.0f};  ///< ground box around every node's start (x, z)
    glm::vec2 m_starts_max{0.0f};
    /// The live rockets of the last setThreats when it left some out (shared, not copied, when
    /// the threats carry their index): trackRocketsNowInReach looks at those near it again.
    std::shared_ptr<const RocketIndex> m_threat_rockets;
    mutable std::vector<std::uint32_t> m_rockets_near;  ///< scratch: rocketsNear's answer
    /// A rocket in threatChanges' ranking by approach.
    struct RankedRocket {
        float approach;
        int slot;              ///< tracked: its slot; a newcomer: -1
        std::uint32_t rocket;  ///< a newcomer's position in Threats::rockets
    };
    mutable std::vector<RankedRocket> m_ranked;  ///< scratch: threatChanges'
    // The last look at the threats that setThreats applied (threatChanges starts from it):
    bool m_full_look = true;  ///< none since the tree was made or reset: look at every rocket
    std::uint32_t m_seen_below = 0;  ///< rockets with a lower id have been looked at
    /// Ids: within reach, untracked (slots full). Never a tracked one: a rocket is tracked only
    /// by setThreats and trackRocketsNowInReach, and each rebuilds this list without those.
    std::vector<std::uint32_t> m_waiting;
    NodeIndex m_look_root = kNoNode;  ///< the root then
    std::uint16_t m_look_root_generation = 0;
    glm::vec2 m_look_starts_min{0.0f};  ///< the box of node starts then
    glm::vec2 m_look_starts_max{0.0f};
    /// More rockets launched since the last look than this are found through the grid (fewer:
    /// by a scan of their bounds).
    static constexpr std::size_t kNewRocketsByGrid = 256;
    std::optional<glm::vec2> m_command;
    std::pair<int, int> m_loop{0, 0};  ///< source clips of a loop being broken, or none
    world::AvatarHandle m_self;
    /// Reservations (PlannerSettings::avoid_avatars_reserve, with stop paths in the context).
    bool m_reserve = false;
    std::size_t m_self_hint = 0;  ///< where m_self was in the forecast last time
    std::vector<motion::MotionSegment> m_reserve_motion;  ///< clearOfReservations()'s scratch
    // scratch: gatherNeighbours' answer (forecast indices, their boxes over the span), and
    // those of them whose box meets one clip instance's
    std::vector<std::uint32_t> m_neighbours;
    std::vector<motion::Aabb> m_neighbour_bounds;
    /// Until when each neighbour's motion is sampled: past it, one that yields to this avatar
    /// holds its last committed pose (infinity for one this avatar yields to: played on).
    std::vector<double> m_neighbour_until;
    std::vector<std::uint32_t> m_meeting;      ///< indices into m_neighbours
    std::vector<NodeIndex> m_recheck_walk;     ///< recheckAvatars()'s scratch
    std::vector<NodeIndex> m_recheck_parents;  ///< recheckAvatars()'s: of nodes that collide now
    std::vector<CameraThreat> m_cameras;
    bool m_dodging = false;  ///< any live rocket or camera (kept by setThreats and reset)
    std::array<RocketSlot, kMaxRocketSlots> m_rockets{};
    ActiveRockets m_active;
    // What changed in the threats since the last re-score: a node's avoid rate is a minimum,
    // so a new rocket only lowers it (a minimum with the new rocket's rate), and a rocket that
    // ended changes it only where it was the least; cameras moving make it be computed again.
    std::uint32_t m_added_slots = 0;  ///< slots of rockets tracked since
    RocketSegments m_removed;         ///< flights of rockets that ended since
    bool m_cameras_changed = false;
    world::NearbyObstacles m_near;       ///< scratch: the obstacles near the node being expanded
    std::vector<motion::Aabb> m_bounds;  ///< scratch: the clip bounds of its successors
    Frontier m_frontier;
    std::uint32_t m_sequence = 0;
    std::vector<NodeIndex> m_stack;  ///< scratch: the walks that free, re-root and re-check
    std::vector<std::uint32_t> m_stack_rockets;       ///< scratch: trackRockets' slots a node
    std::vector<const RocketThreat*> m_taking;        ///< scratch: setThreats' rockets taken
    std::vector<std::pair<NodeIndex, float>> m_walk;  ///< scratch: the re-score's (node, W_expand)
    mutable TreeCounters m_counters;  ///< bookkeeping: const questions count their work too
    /// Changes with everything threatChanges reads (slots, the nodes' box, the root, cameras).
    std::uint64_t m_version = 0;
    mutable ThreatChanges m_changes;  ///< changesFor()'s answer, for these:
    mutable std::uint64_t m_changes_serial = 0;
    mutable std::uint64_t m_changes_version = 0;
    mutable std::int64_t m_changes_work = 0;  ///< threatWork's answer for that look
};

}  // namespace feint::planner
