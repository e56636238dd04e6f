#pragma once

#include "motion/Aabb.h"

#include <glm/vec2.hpp>

namespace feint::world {

/// The playing field on the ground plane; its edges act as walls of unlimited height.
struct FieldBounds {
    glm::vec2 min{-50.0f};  ///< (x, z) corner (metres)
    glm::vec2 max{50.0f};   ///< (x, z) corner (metres)

    /// True when the box lies within the field on x and z (touching the edge is inside).
    bool contains(const motion::Aabb& box) const {
        return box.min.x >= min.x && box.max.x <= max.x && box.min.z >= min.y && box.max.z <= max.y;
    }
};

}  // namespace feint::world
