#pragma once

#include "motion/MotionSegment.h"
#include "planner/NodePool.h"
#include "planner/PlanBudget.h"
#include "planner/PlannerContext.h"
#include "planner/PlannerSettings.h"
#include "planner/Threats.h"
#include "planner/TreeCounters.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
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
///   top-down and its frontier rebuilt at once, so no expansion or commit uses a stale score.
class MotionTree {
  public:
    MotionTree(const PlannerContext& context, const PlannerSettings& settings);

    /// Starts over from the clip being played now.
    void reset(const motion::MotionSegment& playing, float health);

    /// The commanded direction on the ground (world x, z; normalised here), or none.
    void setCommand(std::optional<glm::vec2> direction);
    /// The threats now; rockets are matched by id to what the tree already knows. A rocket the
    /// tree does not track yet is taken only if its flight (from launch to its predicted end)
    /// passes within `reachMarginM()` of the ground box around every node's start: no body part
    /// of any node can come closer, so it could neither hit a node nor lower an avoid rate, and
    /// leaving it out changes no score. Rockets left out are looked at again here on every call
    /// and at the end of `grow` whenever the tree spread, so no commit misses one; a tracked
    /// rocket is kept until it ends.
    void setThreats(const Threats& threats);
    /// Metres around a node's start (on the ground) within which its body parts and its
    /// position for the avoid rates lie, plus alert_range_m: the largest distance of any frame's
    /// ground from frame 0, plus the largest horizontal extent of a clip's bound, plus D_max.
    float reachMarginM() const { return m_margin_m; }
    /// The avatar's health now (after a hit).
    void setHealth(float health);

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
    /// The root child that commit() would choose now (kNoNode if the root has no child).
    NodeIndex bestChild() const;
    /// The nodes of the path commit() favours, from the root's child down (for the overlay).
    std::vector<NodeIndex> bestPath() const;

  private:
    struct FrontierEntry {
        float priority;
        std::uint32_t sequence;
        NodeIndex index;
        std::uint16_t generation;
    };
    struct RocketSlot {
        bool active = false;
        RocketThreat rocket;
        glm::vec3 end{0.0f};  ///< where it ends (its predicted end), for the avoid rate
    };
    static constexpr int kMaxRocketSlots = 32;

    bool dodging() const;
    /// Whether a rocket's flight from launch to its predicted end comes within reach.
    bool withinReach(const RocketThreat& rocket) const;
    /// Takes a slot for a rocket and checks every node against it; false when no slot is free.
    bool trackRocket(const RocketThreat& rocket);
    void includeStart(const glm::vec2& position);
    /// Tracks the rockets left out by setThreats that the spread tree now reaches.
    void trackRocketsNowInReach();
    void updateDodging();
    bool expandable(const TreeNode& n) const;
    void expand(NodeIndex index);
    void propagateDoom(NodeIndex index);
    void scoreNode(NodeIndex index);
    /// Rockets (slot bits) that would still hit a leaf if the avatar held its last pose from
    /// the leaf's end until each rocket's predicted end (the common horizon of the analysis).
    std::uint32_t tailHits(const TreeNode& n) const;
    std::uint32_t predictHits(int clip, const motion::Placement& placement, double start_s,
                              std::uint32_t slots) const;
    void rescoreAll();
    void rebuildFrontier();
    void pushFrontier(NodeIndex index);
    void freeSubtree(NodeIndex index);
    void pruneBelowRootChildren();
    NodeIndex chooseChild() const;
    void evaluate() const;

    PlannerContext m_context;
    PlannerSettings m_settings;
    NodePool m_pool;
    NodeIndex m_root = kNoNode;
    double m_root_time_s = 0.0;
    float m_root_health = 0.0f;
    float m_margin_m = 0.0f;       ///< see reachMarginM()
    glm::vec2 m_starts_min{0.0f};  ///< ground box around every node's start (x, z)
    glm::vec2 m_starts_max{0.0f};
    std::vector<RocketThreat> m_out_of_reach;  ///< live rockets left out by the last setThreats
    std::optional<glm::vec2> m_command;
    std::vector<CameraThreat> m_cameras;
    bool m_dodging = false;  ///< any live rocket or camera (kept by setThreats and reset)
    std::array<RocketSlot, kMaxRocketSlots> m_rockets{};
    std::vector<FrontierEntry> m_frontier;  // a max-heap
    std::uint32_t m_sequence = 0;
    // Scratch for traversals and the analysis (sized once; const analyses reuse them).
    mutable std::vector<NodeIndex> m_stack;
    mutable std::vector<NodeIndex> m_order;
    mutable std::vector<float> m_score_value;   // Figure 6.6 per node
    mutable std::vector<float> m_score_health;  // best leaf health below
    mutable std::vector<float> m_score_avoid;   // that leaf's path minimum avoid rate
    TreeCounters m_counters;
};

}  // namespace feint::planner
