#pragma once

#include "motion/BodyPart.h"
#include "motion/Clip.h"
#include "motion/ForwardKinematics.h"
#include "motion/Skeleton.h"

#include <vector>

namespace feint::motion {

/// Measurements of one clip, in its own frame (frame 0 stands at the origin facing +Z).
struct ClipMeasures {
    double duration_s = 0.0;       ///< frames / fps (seconds)
    float forward_m = 0.0f;        ///< last frame's ground position along +Z (metres)
    float lateral_m = 0.0f;        ///< last frame's ground position along +X, the left (metres)
    float turn_deg = 0.0f;         ///< last frame's heading, positive to the left (degrees)
    float max_height_m = 0.0f;     ///< highest top of any box over the clip (metres)
    float min_height_m = 0.0f;     ///< lowest bottom of any box over the clip (metres)
    float max_part_step_m = 0.0f;  ///< most any box centre moves from one frame to the next
    float max_feet_clearance_m = 0.0f;  ///< the most both soles are off the ground at once
    float max_depth_m = 0.0f;           ///< widest extent of the figure along Z over the clip
    float min_width_m = 0.0f;           ///< narrowest extent of the figure along X over the clip
};

/// One stretch of frames during which a foot is on the ground.
struct Stance {
    BodyPart foot = BodyPart::FootLeft;
    int first = 0;         ///< first frame of the stretch
    int last = 0;          ///< last frame of the stretch
    float drift_m = 0.0f;  ///< most the foot box centre moves on the ground from `first`
};

/// The 16 boxes of every frame of a clip, in the clip's frame.
std::vector<PartBoxes> clipBoxes(const Clip& clip, const Skeleton& skeleton);

/// The largest distance any box centre moves between two sets of boxes (metres).
float largestPartStep(const PartBoxes& a, const PartBoxes& b);

/// The measurements of a clip played at `fps`.
ClipMeasures measureClip(const Clip& clip, float fps, const Skeleton& skeleton);

/// The stretches of frames during which each foot's sole is within `contact_m` of the ground,
/// with how far the foot slides over each.
std::vector<Stance> footStances(const Clip& clip, const Skeleton& skeleton,
                                float contact_m = 0.01f);

}  // namespace feint::motion
