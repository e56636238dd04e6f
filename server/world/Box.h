#pragma once

#include "motion/Aabb.h"

#include <string>

namespace feint::world {

/// One static obstacle box of a scene: which object it belongs to, which part of it, and where
/// it stands (world space, metres).
struct Box {
    std::string object;  ///< the object's name in the scene file
    std::string part;    ///< the part's name inside the object ("roof", "wing_1", ...)
    motion::Aabb box;    ///< world-space box
};

}  // namespace feint::world
