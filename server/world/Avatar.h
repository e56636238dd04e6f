#pragma once

#include "motion/MotionSegment.h"

#include <cstdint>
#include <deque>

namespace feint::world {

/// An avatar of a world: its health and its committed motion, a queue of segments each
/// starting at its predecessor's blend window. The front segment is the one playing (or the
/// one that played last); segments that finished are dropped as time moves on.
struct Avatar {
    double health = 100.0;                       ///< hit points; never below 0
    std::deque<motion::MotionSegment> segments;  ///< committed motion, in time order
    std::uint64_t segments_committed = 0;        ///< every segment ever appended (incl. dropped)
    int hits_taken = 0;                          ///< rockets that hit this avatar
    /// Times its motion was started over (World::restartMotion, respawnAvatar): the motion past
    /// its queue changed without a commit, and the clips it had chosen are gone.
    std::uint64_t motion_restarts = 0;
};

}  // namespace feint::world
