#pragma once

#include "motion/Clip.h"
#include "motion/Skeleton.h"

#include <string>
#include <vector>

namespace feint::motion {

/// A small continuous change to a clip's root path: its ground displacement scaled, a drift to
/// the side and a turn, each spread over the clip so that frame 0 is unchanged and the change
/// is whole at the frame its successors start (`end_frame`). Planted feet stay where they are:
/// the legs reach them by two-bone inverse kinematics.
struct ClipWarp {
    float stride = 1.0f;  ///< scale of the root's ground displacement (1: as recorded)
    float drift_m =
        0.0f;  ///< metres across the way the clip travels, to its left (negative: right)
    float turn_rad = 0.0f;  ///< heading change, positive to the left (radians)

    /// A short name for clip names and reports, e.g. "stride 115%", "drift left 0.10 m".
    std::string describe() const;
};

/// The warps every warpable clip gets as variants: stride 85% and 115%, drift 0.1 m either
/// way, turn 10 degrees either way (one parameter at a time).
std::vector<ClipWarp> standardWarps();

/// Whether a clip can be warped with its feet held: it walks (no moment with both soles more
/// than 5 cm off the ground, no hand on the ground) and no foot is planted from frame 0 to
/// `end_frame` (a foot that must stay and move at once).
bool warpable(const Clip& clip, const Skeleton& skeleton, int end_frame);

/// The frames of a clip played with a warp. Frame 0 is the clip's own; the root's ground path
/// is changed by the warp's share at each frame (a smoothstep from frame 0 to `end_frame`,
/// whole from there on); every foot on the ground (ClipAnalysis' stances) is held at one
/// place and heading through its stance, the legs solved to reach it, and between stances the
/// feet move from one hold to the next.
std::vector<Pose> warpedFrames(const Clip& clip, const Skeleton& skeleton, const ClipWarp& warp,
                               int end_frame);

}  // namespace feint::motion
