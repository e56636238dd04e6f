#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>

namespace feint::planner {

// The thesis' expansion-priority terms (equations 7.1-7.14, Figures 6.18 and 6.19), as pure
// functions so that each can be tested on hand-computed values. Where the thesis is ambiguous
// the choice is stated at the function. The small ones are defined here, inline: every node
// of every tree is scored with them.

/// Eq. 7.1-7.2, M_position = u . v: the way a node makes in the commanded direction, in metres.
/// Choices: v = P_node - P_origin is not normalised, so a node 3 m ahead scores three times one
/// 1 m ahead, and a node behind, beside or on the spot scores 0 rather than a negative value. It
/// is not multiplied into M_path (eq. 7.4 keeps only the preferences and avoid rates), so a
/// step aside or back on the way round an obstacle does not zero everything after it. While
/// following a command, Figure 6.6 sums the difference of this term between a node's end and
/// its start (the way it gains), so each metre counts once (see README.md, "Scores").
inline float positionMatch(const glm::vec2& command_dir, const glm::vec2& origin,
                           const glm::vec2& node_pos) {
    return std::max(0.0f, glm::dot(command_dir, node_pos - origin));
}

/// The way (metres) a node that makes none (M_position 0: a turn on the spot, a step aside or
/// back) is expanded as if it had made: it scores 0, yet what follows it may, so it is expanded
/// after the nodes that make way, in the order of its path's preferences and age. Only the
/// order of expansion uses it, never a path's value.
inline constexpr float kNoWayExpansionM = 0.1f;

/// Eq. 7.5 and its mirror: M_aging = 1 - mu_aging * (t_node - t_avatar), floored at 0 so a far
/// future node never scores negative.
inline float agingFactor(float mu_aging, double t_node_s, double t_avatar_s) {
    return std::max(0.0f, 1.0f - mu_aging * static_cast<float>(t_node_s - t_avatar_s));
}

/// Eq. 7.12: M_depth = 1 + mu_depth * (t_node - t_avatar).
inline float depthFactor(float mu_depth, double t_node_s, double t_avatar_s) {
    return 1.0f + mu_depth * static_cast<float>(t_node_s - t_avatar_s);
}

/// Eq. 7.13: M_blood = 1 - mu_blood * (B_avatar - B_node), floored at 0.
inline float bloodFactor(float mu_blood, float health_avatar, float health_node) {
    return std::max(0.0f, 1.0f - mu_blood * (health_avatar - health_node));
}

/// Figure 6.18 / eq. 7.8: avoid rate of a position against one rocket's path from `start` to
/// `end`. Choice: b is clamped to [0, 1], so the distance is to the segment the rocket will
/// actually fly (a rocket that has passed, or ends at a wall, is no threat beyond its ends).
/// Returns 1 when the distance exceeds d_max, else distance / d_max.
float rocketAvoidRate(const glm::vec3& rocket_start, const glm::vec3& rocket_end,
                      const glm::vec3& node_pos, float d_max_m);

/// Figure 6.19 / eq. 7.7: avoid rate against a shooter's future shots. Choice: the angle is
/// between the camera's view direction and the direction from the camera to the node (as
/// printed, camera.pos - node.pos points backwards, which would make a node straight in front of
/// the camera the safest); d = distance * angle approximates the distance of the node from the
/// line of sight. Returns 1 when d exceeds d_max, else d / d_max.
float userAvoidRate(const glm::vec3& camera_pos, const glm::vec3& camera_view,
                    const glm::vec3& node_pos, float d_max_m);

}  // namespace feint::planner
