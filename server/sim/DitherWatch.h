#pragma once

#include "motion/MotionLibrary.h"

#include <optional>
#include <utility>
#include <vector>

namespace feint::sim {

/// Watches the clips an avatar starts while one command holds, for a loop between two
/// opposite clips: a step left and one right, a turn left and one right, a step forward and
/// one back. It is a loop once the last `min_alternations` clips started alternate between
/// the same two opposite clips over at least `min_span_s`; each loop is reported once.
class DitherWatch {
  public:
    /// Opposites are read off the source library's clips (their motion from frame 0 to the
    /// blend window: forward, sideways, turn).
    explicit DitherWatch(const motion::MotionLibrary& source, int min_alternations = 4,
                         double min_span_s = 3.0);

    /// The command changed: what came before is no loop under it.
    void commandChanged();
    /// A source clip started at time_s. Returns the two clips when this start makes a loop.
    std::optional<std::pair<int, int>> started(int source_clip, double time_s);
    /// Whether two source clips move the avatar in opposite ways.
    bool opposite(int a, int b) const;

  private:
    struct Motion {
        float forward_m = 0.0f;
        float lateral_m = 0.0f;
        float turn_rad = 0.0f;
    };
    std::vector<Motion> m_motion;  ///< by clip id - 1
    int m_min_alternations;
    double m_min_span_s;
    std::vector<std::pair<int, double>> m_recent;  ///< (clip, start), the last few
    bool m_reported = false;                       ///< the loop now running was reported
};

}  // namespace feint::sim
