#pragma once

#include "motion/Aabb.h"
#include "motion/Placement.h"

#include <glm/vec3.hpp>

#include <array>

namespace feint::world {

/// A box of any orientation: its center and its three half-axis vectors (metres).
struct OrientedBox {
    glm::vec3 center{0.0f};
    std::array<glm::vec3, 3> half_axes{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};

    /// The axis-aligned box around this box once placed on the ground (turned by the
    /// placement's yaw, then moved).
    motion::Aabb placedBound(const motion::Placement& placement) const;
    /// The same, for a placement prepared once for many boxes.
    motion::Aabb placedBound(const motion::PlacementTransform& placement) const;
};

/// A box axis-aligned in a clip's own frame: its center and half extents (metres). Placing it
/// turns it about +Y, so its world bound depends on the yaw: a tighter bound than a cylinder's.
struct LocalBox {
    glm::vec3 center{0.0f};
    glm::vec3 half{0.0f};

    /// The axis-aligned box around this box once placed (turned by the yaw, then moved).
    motion::Aabb placedBound(const motion::PlacementTransform& placement) const {
        const glm::vec3 c = placement.apply(center);
        const float ac = placement.c < 0.0f ? -placement.c : placement.c;
        const float as = placement.s < 0.0f ? -placement.s : placement.s;
        const glm::vec3 h{ac * half.x + as * half.z, half.y, as * half.x + ac * half.z};
        return motion::Aabb::fromCenterHalf(c, h);
    }
};

/// A vertical cylinder: a rotation-invariant bound (turning about +Y through any point keeps
/// it a cylinder of the same radius), used for early rejects.
struct VerticalCylinder {
    glm::vec2 center{0.0f};  ///< (x, z) of the axis (metres)
    float radius = 0.0f;     ///< metres
    float y_min = 0.0f;      ///< bottom (metres)
    float y_max = 0.0f;      ///< top (metres)

    /// The axis-aligned box around the cylinder once placed.
    motion::Aabb placedBound(const motion::Placement& placement) const;
    /// The same, for a placement prepared once for many cylinders.
    motion::Aabb placedBound(const motion::PlacementTransform& placement) const;
};

}  // namespace feint::world
