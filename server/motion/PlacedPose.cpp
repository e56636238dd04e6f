#include "motion/PlacedPose.h"

#include <cmath>

namespace feint::motion {

glm::quat yawRotation(float yaw) {
    return glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f));
}

Pose placePose(const Placement& placement, const Pose& local) {
    Pose world = local;
    world.root = placement.apply(local.root);
    world.rotations[0] = yawRotation(placement.yaw) * local.rotations[0];
    return world;
}

Pose unplacePose(const Placement& placement, const Pose& world) {
    Pose local = world;
    const glm::vec2 rel = placement.relativeOf({{world.root.x, world.root.z}, 0.0f}).position;
    local.root = {rel.x, world.root.y, rel.y};
    local.rotations[0] = yawRotation(-placement.yaw) * world.rotations[0];
    return local;
}

Placement groundOf(const Pose& pose) {
    const glm::vec3 left = pose.rotations[0] * glm::vec3(1.0f, 0.0f, 0.0f);
    // Yaw y has left = (cos y, 0, -sin y).
    const float yaw = std::atan2(-left.z, left.x);
    return {{pose.root.x, pose.root.z}, wrapAngle(yaw)};
}

Pose blendPoses(const Pose& a, const Pose& b, float t) {
    Pose out;
    out.root = a.root + (b.root - a.root) * t;
    for (std::size_t i = 0; i < kBodyPartCount; ++i) {
        glm::quat qb = b.rotations[i];
        if (glm::dot(a.rotations[i], qb) < 0.0f) {
            qb = -qb;  // the short way round
        }
        out.rotations[i] = glm::normalize(glm::slerp(a.rotations[i], qb, t));
    }
    return out;
}

}  // namespace feint::motion
