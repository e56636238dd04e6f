#include "planner/PriorityTerms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::planner {

float positionMatch(const glm::vec2& command_dir, const glm::vec2& avatar_pos,
                    const glm::vec2& node_pos, float still_radius_m) {
    const glm::vec2 v = node_pos - avatar_pos;
    const float len = glm::length(v);
    if (len < still_radius_m) {
        return 0.5f;
    }
    const float cosine = glm::dot(command_dir, v) / len;
    return std::clamp(0.5f * (1.0f + cosine), 0.0f, 1.0f);
}

float agingFactor(float mu_aging, double t_node_s, double t_avatar_s) {
    return std::max(0.0f, 1.0f - mu_aging * static_cast<float>(t_node_s - t_avatar_s));
}

float depthFactor(float mu_depth, double t_node_s, double t_avatar_s) {
    return 1.0f + mu_depth * static_cast<float>(t_node_s - t_avatar_s);
}

float bloodFactor(float mu_blood, float health_avatar, float health_node) {
    return std::max(0.0f, 1.0f - mu_blood * (health_avatar - health_node));
}

float rocketAvoidRate(const glm::vec3& rocket_start, const glm::vec3& rocket_end,
                      const glm::vec3& node_pos, float d_max_m) {
    const glm::vec3 v = rocket_end - rocket_start;
    const glm::vec3 w = node_pos - rocket_start;
    const float vv = glm::dot(v, v);
    const float b = vv > 0.0f ? std::clamp(glm::dot(w, v) / vv, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 closest = rocket_start + b * v;
    const float d = glm::distance(node_pos, closest);
    return d > d_max_m ? 1.0f : d / d_max_m;
}

float userAvoidRate(const glm::vec3& camera_pos, const glm::vec3& camera_view,
                    const glm::vec3& node_pos, float d_max_m) {
    const glm::vec3 to_node = node_pos - camera_pos;
    const float dist = glm::length(to_node);
    const float view_len = glm::length(camera_view);
    if (dist <= 0.0f || view_len <= 0.0f) {
        return 0.0f;
    }
    const float cosine =
        std::clamp(glm::dot(to_node, camera_view) / (dist * view_len), -1.0f, 1.0f);
    const float d = dist * std::acos(cosine);
    return d > d_max_m ? 1.0f : d / d_max_m;
}

}  // namespace feint::planner
