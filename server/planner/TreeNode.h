#pragma once

#include "motion/Placement.h"

#include <cstdint>

namespace feint::planner {

/// Index of a node in its tree's pool; kNoNode for none.
using NodeIndex = std::int32_t;
inline constexpr NodeIndex kNoNode = -1;

/// One clip instance in a feasible motion tree: where and when a clip would play, and what the
/// strategy scored it. Exactly 64 bytes; children are a singly linked list through
/// `next_sibling`, so a node never owns memory of its own.
struct TreeNode {
    float t_rel_s = 0.0f;         ///< start time, seconds after the root's start
    motion::Placement placement;  ///< where frame 0 stands
    float priority = 0.0f;        ///< Figure 6.6's term: W_expand, or following a command
                                  ///< without threats the way gained (README.md, "Scores")
    float m_path = 1.0f;          ///< product of M_command from the root's child to here
    float avoid = 1.0f;           ///< this node's R_Avoid (eq. 7.9); 1 without threats
    float min_avoid = 1.0f;       ///< minimum avoid rate from the root's child to here
    float health = 0.0f;          ///< predicted health at the end of this node
    std::uint32_t own_hits = 0;   ///< rocket slots predicted to hit during this clip
    std::uint32_t path_hits = 0;  ///< rocket slots predicted to hit on the path to here
    NodeIndex parent = kNoNode;
    NodeIndex first_child = kNoNode;
    NodeIndex next_sibling = kNoNode;
    std::uint16_t clip = 0;
    std::uint16_t depth = 0;  ///< 0 for the root
    std::uint8_t flags = 0;
    std::uint8_t collision_frame = 0;  ///< first colliding frame, when kCollided
    std::uint16_t generation = 0;      ///< bumped each time the slot is reused

    static constexpr std::uint8_t kCollided = 1;  ///< a dead leaf: never expanded, scores 0
    static constexpr std::uint8_t kExpanded = 2;  ///< its successors have been instantiated
    static constexpr std::uint8_t kInUse = 4;
    /// Every child is dead: whatever follows this clip collides, so it is as dead as they are.
    static constexpr std::uint8_t kDoomed = 8;
    /// Reached by a transition found inside a clip (MotionGraph), not the clip going on or one
    /// of the clips' own: its preference is lowered by found_transition_preference.
    static constexpr std::uint8_t kFoundTransition = 16;
    /// A warps graph's node expanded into its clips as recorded only (too deep then, or on a
    /// starved budget, for the variants); see MotionTree::widenable.
    static constexpr std::uint8_t kCoreOnly = 32;

    bool collided() const { return (flags & kCollided) != 0; }
    bool doomed() const { return (flags & kDoomed) != 0; }
    /// Collided or doomed: scores 0, never expanded, chosen only when nothing else is left.
    bool dead() const { return (flags & (kCollided | kDoomed)) != 0; }
    bool expanded() const { return (flags & kExpanded) != 0; }
};

static_assert(sizeof(TreeNode) == 64, "a tree node is budgeted at 64 bytes");

}  // namespace feint::planner
