#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace feint::motion {

/// Where a clip instance stands on the ground: a position on the ground plane and a heading.
///
/// Conventions used throughout Feint: Y is up, units are metres and radians. `position.x` is
/// world X and `position.y` is world Z. Yaw 0 faces +Z; a positive yaw turns to the left
/// (counter-clockwise seen from above), so the forward vector is (sin yaw, 0, cos yaw) and the
/// avatar's left is (cos yaw, 0, -sin yaw).
struct Placement {
    glm::vec2 position{0.0f};  ///< (x, z) on the ground (metres)
    float yaw = 0.0f;          ///< heading (radians), wrapped to (-pi, pi]

    /// Unit forward vector on the ground plane, as (x, z).
    glm::vec2 forward() const;
    /// Unit vector to the avatar's left on the ground plane, as (x, z).
    glm::vec2 left() const;

    /// Maps a point given in this placement's frame (+Z forward, +X left, +Y up) to world space.
    glm::vec3 apply(const glm::vec3& local) const;
    /// Rotates a direction given in this placement's frame to world space.
    glm::vec3 rotate(const glm::vec3& local) const;

    /// The placement `relative` (expressed in this placement's frame) in world space.
    Placement compose(const Placement& relative) const;
    /// The placement `world` expressed in this placement's frame (inverse of compose).
    Placement relativeOf(const Placement& world) const;
};

/// A placement prepared for transforming many points: its yaw's cosine and sine computed once
/// (the collision checks place 16 boxes per frame; one sincos instead of 64).
struct PlacementTransform {
    explicit PlacementTransform(const Placement& placement);

    /// Rotates a direction given in the placement's frame to world space.
    glm::vec3 rotate(const glm::vec3& local) const {
        return {c * local.x + s * local.z, local.y, -s * local.x + c * local.z};
    }
    /// Maps a point given in the placement's frame to world space.
    glm::vec3 apply(const glm::vec3& local) const {
        const glm::vec3 r = rotate(local);
        return {r.x + position.x, r.y, r.z + position.y};
    }

    glm::vec2 position;
    float c;  ///< cos(yaw)
    float s;  ///< sin(yaw)
};

/// Wraps an angle (radians) to (-pi, pi].
float wrapAngle(float radians);

}  // namespace feint::motion
