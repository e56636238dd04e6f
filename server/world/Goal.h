#pragma once

#include <glm/vec2.hpp>

#include <string>

namespace feint::world {

/// A named target area on the ground: reached when the avatar's root is within the radius.
struct Goal {
    std::string name;
    glm::vec2 position{0.0f};  ///< (x, z) in metres
    float radius_m = 1.0f;     ///< reach radius (metres)

    /// True when a ground point (x, z) lies within the goal's radius (the rim counts).
    bool reachedBy(const glm::vec2& point) const;
};

}  // namespace feint::world
