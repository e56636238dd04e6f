#include "motion/Placement.h"

#include <cmath>

namespace feint::motion {

float wrapAngle(float radians) {
    constexpr float kPi = 3.14159265358979323846f;
    constexpr float kTwoPi = 2.0f * kPi;
    float wrapped = std::fmod(radians + kPi, kTwoPi);
    if (wrapped <= 0.0f) {
        wrapped += kTwoPi;
    }
    return wrapped - kPi;
}

glm::vec2 Placement::forward() const {
    return {std::sin(yaw), std::cos(yaw)};
}

glm::vec2 Placement::left() const {
    return {std::cos(yaw), -std::sin(yaw)};
}

PlacementTransform::PlacementTransform(const Placement& placement)
    : position(placement.position), c(std::cos(placement.yaw)), s(std::sin(placement.yaw)) {}

// Rotation about +Y by yaw: +Z goes to (sin, 0, cos), +X goes to (cos, 0, -sin).
glm::vec3 Placement::rotate(const glm::vec3& local) const {
    return PlacementTransform(*this).rotate(local);
}

glm::vec3 Placement::apply(const glm::vec3& local) const {
    return PlacementTransform(*this).apply(local);
}

Placement Placement::compose(const Placement& relative) const {
    const glm::vec3 p = apply({relative.position.x, 0.0f, relative.position.y});
    return {{p.x, p.z}, wrapAngle(yaw + relative.yaw)};
}

Placement Placement::relativeOf(const Placement& world) const {
    const float c = std::cos(yaw);
    const float s = std::sin(yaw);
    const glm::vec2 d = world.position - position;
    // Inverse rotation of rotate().
    return {{c * d.x - s * d.y, s * d.x + c * d.y}, wrapAngle(world.yaw - yaw)};
}

}  // namespace feint::motion
