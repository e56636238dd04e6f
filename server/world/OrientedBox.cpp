#include "world/OrientedBox.h"

#include <cmath>

namespace feint::world {

motion::Aabb OrientedBox::placedBound(const motion::Placement& placement) const {
    return placedBound(motion::PlacementTransform(placement));
}

motion::Aabb OrientedBox::placedBound(const motion::PlacementTransform& placement) const {
    const glm::vec3 c = placement.apply(center);
    glm::vec3 half(0.0f);
    for (const glm::vec3& a : half_axes) {
        const glm::vec3 r = placement.rotate(a);
        half += glm::vec3(std::fabs(r.x), std::fabs(r.y), std::fabs(r.z));
    }
    return motion::Aabb::fromCenterHalf(c, half);
}

motion::Aabb VerticalCylinder::placedBound(const motion::Placement& placement) const {
    return placedBound(motion::PlacementTransform(placement));
}

motion::Aabb VerticalCylinder::placedBound(const motion::PlacementTransform& placement) const {
    const glm::vec3 c = placement.apply({center.x, 0.0f, center.y});
    return {{c.x - radius, y_min, c.z - radius}, {c.x + radius, y_max, c.z + radius}};
}

}  // namespace feint::world
