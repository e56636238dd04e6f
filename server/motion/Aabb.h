#pragma once

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace feint::motion {

/// An axis-aligned box in world space (unit: metres), given by its two corners.
struct Aabb {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    /// The box around a center with half extents.
    static Aabb fromCenterHalf(const glm::vec3& center, const glm::vec3& half) {
        return {center - half, center + half};
    }

    /// The empty box: grows to whatever it is merged with.
    static Aabb empty() { return {glm::vec3(1e30f), glm::vec3(-1e30f)}; }

    /// True when the boxes share any point (touching counts as overlapping).
    bool overlaps(const Aabb& other) const {
        return min.x <= other.max.x && other.min.x <= max.x && min.y <= other.max.y &&
               other.min.y <= max.y && min.z <= other.max.z && other.min.z <= max.z;
    }

    /// Grows this box to contain another.
    void merge(const Aabb& other) {
        min = glm::min(min, other.min);
        max = glm::max(max, other.max);
    }

    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
};

}  // namespace feint::motion
