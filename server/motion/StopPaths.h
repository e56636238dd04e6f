#pragma once

#include "motion/MotionLibrary.h"

#include <cstdint>
#include <vector>

namespace feint::motion {

/// The quickest way from every clip of a library to standing still: a clip that plays on in
/// place (it is its own successor and its successor placement moves the root less than 1 cm
/// and turns it less than a degree, the Stand of the thesis' graph). For each clip, the
/// successor that begins the quickest such way (least seconds played before the resting clip
/// starts; ties to the lower id), so that the way from a clip's `next()` is the rest of the
/// way from the clip: a way to stop, once taken, stays the same at every step.
///
/// This is what every avatar may assume of a neighbour past the motion it has committed
/// (PlannerSettings::avoid_avatars): it stops the quickest way and stands. Knockout clips
/// (Clip::knockout) keep their ways among themselves, as no other clip leads into them and
/// they lead into no other: a looping knockout clip that lies still rests (a knocked-out
/// neighbour lies where it fell), and the collapse before it stops through it.
class StopPaths {
  public:
    explicit StopPaths(const MotionLibrary& library);

    /// Whether clip plays on in place (a resting clip).
    bool rests(int clip) const { return m_rests[static_cast<std::size_t>(clip - 1)] != 0; }
    /// Whether a resting clip can be reached from clip.
    bool reachesRest(int clip) const { return next(clip) != 0; }
    /// The successor of clip that begins its quickest way to rest (clip itself for a resting
    /// clip; 0 when no resting clip can be reached).
    int next(int clip) const { return m_next[static_cast<std::size_t>(clip - 1)]; }
    /// Seconds clip and the clips of its way play before a resting clip starts (0 for a
    /// resting clip; negative when none can be reached).
    double secondsToRest(int clip) const { return m_seconds[static_cast<std::size_t>(clip - 1)]; }

  private:
    std::vector<std::uint8_t> m_rests;
    std::vector<int> m_next;
    std::vector<double> m_seconds;
};

}  // namespace feint::motion
