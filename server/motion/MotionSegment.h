#pragma once

#include "motion/Placement.h"

namespace feint::motion {

/// One committed clip instance of an avatar: which clip, when it starts and where. An avatar's
/// motion is the sequence of its segments; each starts at its predecessor's blend window
/// (MotionLibrary::advanceSeconds after it), placed at its successorPlacement.
struct MotionSegment {
    int clip = 0;               ///< clip id in the motion library
    double start_time_s = 0.0;  ///< simulation time at which frame 0 plays (seconds)
    Placement placement;        ///< where frame 0 stands in the world
};

}  // namespace feint::motion
