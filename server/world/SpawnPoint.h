#pragma once

#include "motion/Placement.h"

#include <string>

namespace feint::world {

/// A named place where an avatar may start, with its heading.
struct SpawnPoint {
    std::string name;
    motion::Placement placement;  ///< position (x, z) in metres, yaw in radians
};

}  // namespace feint::world
