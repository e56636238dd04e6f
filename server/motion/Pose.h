#pragma once

#include "motion/BodyPart.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace feint::motion {

/// A pose of the figure: the root (pelvis joint) position and orientation, plus each part's
/// rotation relative to its parent. `rotations[Pelvis]` is the root orientation itself.
/// Positions are in metres, in whatever frame the pose is expressed (a clip's own frame, or
/// the world).
struct Pose {
    glm::vec3 root{0.0f};
    std::array<glm::quat, kBodyPartCount> rotations{};

    Pose() { rotations.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)); }
};

/// The world transform of one part: its joint position and orientation.
struct PartTransform {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

/// Every part's world transform for one pose.
using PartTransforms = std::array<PartTransform, kBodyPartCount>;

}  // namespace feint::motion
