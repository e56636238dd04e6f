#pragma once

#include "motion/Aabb.h"
#include "motion/Pose.h"
#include "motion/Skeleton.h"

#include <array>

namespace feint::motion {

/// The 16 axis-aligned boxes of a posed figure, one per body part.
using PartBoxes = std::array<Aabb, kBodyPartCount>;

/// Each part's transform for a pose (in the pose's frame).
PartTransforms forwardKinematics(const Skeleton& skeleton, const Pose& pose);

/// The axis-aligned box around one part's oriented box.
Aabb partBox(const PartDefinition& part, const PartTransform& transform);

/// The axis-aligned boxes of every part of a posed figure.
PartBoxes partBoxes(const Skeleton& skeleton, const PartTransforms& transforms);

}  // namespace feint::motion
