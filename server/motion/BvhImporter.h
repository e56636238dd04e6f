#pragma once

#include "motion/BvhFile.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/MotionLibrary.h"
#include "motion/Pose.h"

#include <string>
#include <vector>

namespace feint::motion {

/// What to take from a BVH file and how to resample it.
struct BvhImportSettings {
    double fps = 30.0;    ///< frame rate of the result (frames per second)
    int first_frame = 0;  ///< first source frame (0-based)
    int last_frame = -1;  ///< last source frame, inclusive; -1: see frame_count
    /// 0: as many frames as fit in [first, last] at `fps` (last = -1: the file's last frame).
    /// N > 0: exactly N frames. Without `stretch`, they are taken at `fps` from first_frame
    /// (last = -1), or [first, last] must hold exactly N (else BvhError). With `stretch`, the
    /// range [first, last] is time-warped onto N frames.
    int frame_count = 0;
    bool stretch = false;          ///< see frame_count
    double units_to_metres = 0;    ///< > 0: overrides the map's unit (metres per file unit)
    bool scale_to_figure = false;  ///< root scaled by our leg length over theirs (BvhRetargeter)
};

/// An imported clip's frames and where they came from.
struct BvhImport {
    std::vector<Pose> frames;   ///< at settings.fps, re-based: frame 0 stands at the origin
    double first_time_s = 0.0;  ///< source time of frame 0 (seconds)
    double last_time_s = 0.0;   ///< source time of the last frame (seconds)
    double speed = 1.0;         ///< source seconds per result second (1 unless stretched)
    double root_scale = 1.0;    ///< metres per BVH unit applied to the root
};

/// Retargets and resamples a BVH file's frames (linear interpolation of the root, slerp of
/// the rotations between source frames). Throws BvhError (naming `origin`) on a bad range or
/// map, and when a result frame is not finite.
BvhImport importBvh(const BvhFile& file, const BvhSkeletonMap& map,
                    const BvhImportSettings& settings, const std::string& origin);

/// A copy of a library with one clip's frames replaced (name, successors, preference kept;
/// its inverse clips follow). Throws MotionLibraryError when the clip does not exist, is an
/// inverse clip, or the frame count differs from the clip's.
MotionLibrary replaceClipFrames(const MotionLibrary& library, int clip_id,
                                std::vector<Pose> frames);

}  // namespace feint::motion
