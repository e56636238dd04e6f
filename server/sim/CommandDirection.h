#pragma once

#include "world/Command.h"

#include <glm/vec2.hpp>

namespace feint::sim {

/// The world direction (x, z) of a command given the direction taken as forward (a scene's
/// forward axis, or a pilot's view): forward itself, back its opposite, left forward turned a
/// quarter counter-clockwise seen from above (+X for forward +Z), right the opposite of left.
glm::vec2 commandDirection(world::Command command, const glm::vec2& forward);

}  // namespace feint::sim
