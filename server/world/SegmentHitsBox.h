#pragma once

#include "motion/Aabb.h"

#include <glm/vec3.hpp>

#include <optional>

namespace feint::world {

/// Exact segment-versus-box test (slab method): the fraction in [0, 1] along p0 -> p1 at which
/// the segment enters the box; 0 when p0 is already inside; nullopt when they never meet.
/// Touching counts (a segment grazing a face or an edge hits), and segments parallel to a slab
/// hit only when they lie within it. A zero-length segment hits when its point is in the box.
std::optional<float> segmentHitsBox(const glm::vec3& p0, const glm::vec3& p1,
                                    const motion::Aabb& box);

}  // namespace feint::world
