#pragma once

#include "motion/MotionSegment.h"
#include "planner/PlanBudget.h"
#include "planner/PlannerContext.h"
#include "planner/PlannerSettings.h"
#include "planner/Threats.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace feint::bench {

/// The feasible motion tree planner written plainly, the way the thesis describes it, as the
/// yardstick of planner::MotionTree: every node is its own heap object owning its children,
/// every frame of a new clip instance is checked against every box of the scene (no broadphase,
/// no bounding-volume rejects), and every frame a live rocket flies through is swept against
/// all 16 part boxes. It scores with the same terms (planner/PriorityTerms.h), expands in the
/// same order, re-scores on the same events and commits by the same analyses, so on the same
/// inputs under node budgets it commits the same clips as MotionTree (with
/// filter_threats_by_reach off: it looks at every live rocket).
class ReferencePlanner {
  public:
    ReferencePlanner(const planner::PlannerContext& context,
                     const planner::PlannerSettings& settings);
    ~ReferencePlanner();
    ReferencePlanner(const ReferencePlanner&) = delete;
    ReferencePlanner& operator=(const ReferencePlanner&) = delete;

    void reset(const motion::MotionSegment& playing, float health);
    void setCommand(std::optional<glm::vec2> direction);
    void setThreats(const planner::Threats& threats);
    void setHealth(float health);
    std::int64_t grow(planner::PlanBudget& budget);
    motion::MotionSegment commit();

    motion::MotionSegment playing() const;
    double commitTime() const;
    std::size_t nodeCount() const { return m_nodes; }
    std::int64_t expansions() const { return m_expansions; }

  private:
    struct Node {
        int clip = 0;
        float t_rel_s = 0.0f;  // seconds after the root's start
        motion::Placement placement;
        Node* parent = nullptr;
        std::vector<std::unique_ptr<Node>> children;
        int depth = 0;
        bool collided = false;
        bool doomed = false;
        bool expanded = false;
        int collision_frame = 0;
        float priority = 0.0f;  // Figure 6.6's term (the way gained, following a command)
        float w_expand = 0.0f;  // eq. 7.6 / 7.14: the frontier's order
        float m_path = 1.0f;
        float avoid = 1.0f;
        float min_avoid = 1.0f;
        float health = 0.0f;
        std::uint32_t own_hits = 0;
        std::uint32_t path_hits = 0;
        // Figure 6.6 and the dodging analysis, filled by evaluate().
        float value = 0.0f;
        float best_health = 0.0f;
        float best_avoid = 0.0f;

        bool dead() const { return collided || doomed; }
    };
    struct Waiting {
        float priority;
        std::uint32_t sequence;
        Node* node;
    };
    struct Slot {
        bool active = false;
        planner::RocketThreat rocket;
        glm::vec3 end{0.0f};
    };
    static constexpr int kSlots = 32;

    bool dodging() const;
    /// A command and no threat: the command's horizon and aging apply (MotionTree's rule).
    bool following() const { return m_command.has_value() && !dodging(); }
    bool expandable(const Node& n) const;
    void expand(Node& n);
    void markDoomed(Node* n);
    void score(Node& n);
    float temporal(const Node& n) const;
    std::uint32_t hitsOf(int clip, const motion::Placement& placement, double start_s,
                         std::uint32_t slots) const;
    std::uint32_t tailHits(const Node& n) const;
    std::uint32_t activeSlots() const;
    void rescore();
    void push(Node& n);
    std::size_t countNodes(const Node& n) const;
    void evaluate(Node& n) const;
    Node* choose();

    planner::PlannerContext m_context;
    planner::PlannerSettings m_settings;
    std::size_t m_capacity;
    std::unique_ptr<Node> m_root;
    std::size_t m_nodes = 0;
    double m_root_time_s = 0.0;
    float m_root_health = 0.0f;
    std::optional<glm::vec2> m_command;
    std::vector<planner::CameraThreat> m_cameras;
    std::array<Slot, kSlots> m_slots{};
    std::vector<Waiting> m_frontier;  // a max-heap
    std::uint32_t m_sequence = 0;
    std::int64_t m_expansions = 0;
};

}  // namespace feint::bench
