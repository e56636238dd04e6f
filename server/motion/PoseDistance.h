#pragma once

#include "motion/BodyPart.h"
#include "motion/Clip.h"
#include "motion/Skeleton.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace feint::motion {

/// The joints of every frame of a clip (the 16 parts' origins), in the clip's frame.
using ClipJoints = std::vector<std::array<glm::vec3, kBodyPartCount>>;

ClipJoints clipJoints(const Clip& clip, const Skeleton& skeleton);

/// The pose distance of blending from frame x of clip A into frame y of clip B over the blend
/// window: the n frames from x and from y, each expressed in the ground frame of its first frame
/// (the blend places B's frame y where A's frame x stands, so this is the gap it must close).
struct WindowGap {
    float joint_m = 0.0f;   ///< the largest distance between a joint and its counterpart
    float root_m = 0.0f;    ///< the roots' distance at the window's first frame
    float turn_deg = 0.0f;  ///< the roots' difference of orientation there (degrees)
};

/// The window gap from frame `x` of `a` into frame `y` of `b` (`ja`, `jb`: their clipJoints);
/// both windows of `n` frames must lie within their clips.
WindowGap windowGap(const Clip& a, const ClipJoints& ja, int x, const Clip& b, const ClipJoints& jb,
                    int y, int n);

}  // namespace feint::motion
