#pragma once

#include "motion/Placement.h"
#include "motion/Pose.h"

namespace feint::motion {

/// A pose expressed in a placement's frame, mapped to the world (root and root orientation).
Pose placePose(const Placement& placement, const Pose& local);

/// A world pose expressed in a placement's frame (the inverse of placePose).
Pose unplacePose(const Placement& placement, const Pose& world);

/// Where a pose stands on the ground: the root projected to the ground, and the heading read
/// off the pelvis' left axis (which stays horizontal through flips about the lateral axis, such
/// as the hand spring, where the forward axis points straight up or down).
Placement groundOf(const Pose& pose);

/// The rotation of a yaw about +Y.
glm::quat yawRotation(float yaw);

/// A pose between two, at weight t in [0, 1] of the second: roots lerped, rotations slerped.
Pose blendPoses(const Pose& a, const Pose& b, float t);

}  // namespace feint::motion
