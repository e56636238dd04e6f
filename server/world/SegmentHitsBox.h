#pragma once

#include "motion/Aabb.h"

#include <glm/vec3.hpp>

#include <optional>

namespace feint::world {

/// Exact segment-versus-box test (slab method): the fraction in [0, 1] along p0 -> p1 at which
/// the segment enters the box; 0 when p0 is already inside; nullopt when they never meet.
/// Touching counts (a segment grazing a face or an edge hits), and segments parallel to a slab
/// hit only when they lie within it. A zero-length segment hits when its point is in the box.
/// Inline: the planner asks it for every rocket, frame and part it checks (the most called
/// function of a crowd's tick).
inline std::optional<float> segmentHitsBox(const glm::vec3& p0, const glm::vec3& p1,
                                           const motion::Aabb& box) {
    const glm::vec3 d = p1 - p0;
    float enter = 0.0f;
    float leave = 1.0f;
    for (int axis = 0; axis < 3; ++axis) {
        const float o = p0[axis];
        const float lo = box.min[axis];
        const float hi = box.max[axis];
        if (d[axis] == 0.0f) {
            // Parallel to this slab: inside it (boundary included) or never.
            if (o < lo || o > hi) {
                return std::nullopt;
            }
            continue;
        }
        const float inv = 1.0f / d[axis];
        float t0 = (lo - o) * inv;
        float t1 = (hi - o) * inv;
        if (t0 > t1) {
            const float tmp = t0;
            t0 = t1;
            t1 = tmp;
        }
        if (t0 > enter) {
            enter = t0;
        }
        if (t1 < leave) {
            leave = t1;
        }
        if (enter > leave) {
            return std::nullopt;
        }
    }
    return enter;
}

}  // namespace feint::world
