#include "planner/PriorityTerms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::planner {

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
