#pragma once

#include "motion/Placement.h"
#include "motion/Pose.h"

#include <string>
#include <vector>

namespace feint::motion {

/// One motion clip of the library: a node of the motion graph (Figure 6.1).
///
/// Frames are expressed in the clip's own frame: the ground placement of frame 0 is the
/// identity (standing at the origin, facing +Z), so a clip instance is placed in the world by
/// one Placement.
struct Clip {
    int id = 0;               ///< the thesis' number, 1..22 (23, 24: the knockout clips)
    std::string name;         ///< the thesis' name
    std::vector<int> next;    ///< ids of the clips that may follow (Figure 6.1)
    float preference = 1.0f;  ///< mu_motion in [0, 1]: lower for more complex motions
    int inverse_of = 0;       ///< non-zero: this clip is that clip played backwards
    /// Non-zero: the successor that goes on with the same motion (a motion graph's piece that
    /// continues this one's source clip, frame for frame), one of `next`. A stream may leave
    /// it out: a segment of this clip with no successor sent is followed by that one.
    int goes_on = 0;
    /// Played only when the avatar is knocked out: the server starts it from whatever plays,
    /// and the planner never reaches it. Its `next` lists only knockout clips, and no other
    /// clip lists it (MotionLibrary checks both); a motion graph finds no transition into or
    /// out of it and never warps it.
    bool knockout = false;
    std::vector<Pose> frames;       ///< one pose per frame, in the clip's own frame
    std::vector<Placement> ground;  ///< derived: groundOf(frames[i]) for every frame

    int frameCount() const { return static_cast<int>(frames.size()); }
};

/// The frames of a clip played backwards, frame for frame, re-based so that the new frame 0
/// stands at the identity placement.
std::vector<Pose> reversedFrames(const std::vector<Pose>& frames);

/// The same frames re-based so that frame 0 stands at the identity placement.
std::vector<Pose> rebasedFrames(const std::vector<Pose>& frames);

/// The pose of a clip at a fractional frame (clamped to the clip), interpolating neighbours.
Pose sampleClip(const Clip& clip, double frame);

}  // namespace feint::motion
