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

/// Eq. 7.1-7.2, M_position = u . v. Choice: v = P_node - P_avatar is normalised, and the cosine
/// is mapped to [0, 1] as (1 + u.v)/2, because M_path multiplies these terms along a path and a
/// negative factor would flip the sign of whole subtrees (two steps back would score as well as
/// two forward). Ahead scores 1, sideways 0.5, behind 0. A node within `still_radius_m` of the
/// avatar (turning on the spot) has no direction and scores the neutral 0.5.
inline float positionMatch(const glm::vec2& command_dir, const glm::vec2& avatar_pos,
                           const glm::vec2& node_pos, float still_radius_m = 0.1f) {
    const glm::vec2 v = node_pos - avatar_pos;
    const float len = glm::length(v);
    if (len < still_radius_m) {
        return 0.5f;
    }
    const float cosine = glm::dot(command_dir, v) / len;
    return std::clamp(0.5f * (1.0f + cosine), 0.0f, 1.0f);
}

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
