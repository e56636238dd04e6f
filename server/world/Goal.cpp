#include "world/Goal.h"

#include <glm/geometric.hpp>

namespace feint::world {

bool Goal::reachedBy(const glm::vec2& point) const {
    return glm::length(point - position) <= radius_m;
}

}  // namespace feint::world
