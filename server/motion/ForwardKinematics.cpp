#include "motion/ForwardKinematics.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace feint::motion {

PartTransforms forwardKinematics(const Skeleton& skeleton, const Pose& pose) {
    PartTransforms out{};
    out[0].position = pose.root;
    out[0].rotation = pose.rotations[0];
    for (std::size_t i = 1; i < kBodyPartCount; ++i) {
        const PartDefinition& part = skeleton.parts[i];
        const PartTransform& parent = out[static_cast<std::size_t>(part.parent)];
        out[i].position = parent.position + parent.rotation * part.joint_offset;
        out[i].rotation = parent.rotation * pose.rotations[i];
    }
    return out;
}

Aabb partBox(const PartDefinition& part, const PartTransform& transform) {
    const glm::mat3 r = glm::mat3_cast(transform.rotation);
    const glm::vec3 center = transform.position + r * part.box_center;
    // Half extent of a rotated box along each world axis: sum of |R_ij| * h_j.
    glm::vec3 half(0.0f);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            half[row] += std::fabs(r[col][row]) * part.box_half[col];
        }
    }
    return Aabb::fromCenterHalf(center, half);
}

PartBoxes partBoxes(const Skeleton& skeleton, const PartTransforms& transforms) {
    PartBoxes boxes{};
    for (std::size_t i = 0; i < kBodyPartCount; ++i) {
        boxes[i] = partBox(skeleton.parts[i], transforms[i]);
    }
    return boxes;
}

}  // namespace feint::motion
