#pragma once

#include "motion/Pose.h"
#include "motion/Skeleton.h"

#include <vector>

namespace feint::motion::synth {

/// Keeps what touches the ground where it touched it: for each frame after the first, the
/// corners of the hand and foot boxes that are within `contact_m` of the ground in it and in
/// the frame before pull the root across the ground by what they slid, weighted by how close
/// to the ground each is, so that a keyed root path cannot carry a planted foot or hand along.
/// A frame with nothing on the ground keeps the ground motion of the frame before (a figure
/// in the air flies on as it left the ground). Heights and rotations are left as they are;
/// only the root's ground path changes. Frames are in the clip's own frame, the ground at
/// y = 0.
void anchorContacts(std::vector<Pose>& frames, const Skeleton& skeleton, float contact_m);

}  // namespace feint::motion::synth
