#include "motion/PoseDistance.h"

#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion {
namespace {

constexpr float kDegreesPerRadian = 57.29578f;

/// A point of a clip's frame expressed in a ground placement's frame (+X left, +Z forward).
glm::vec3 onGround(const Placement& ground, const glm::vec3& p) {
    const glm::vec2 d{p.x - ground.position.x, p.z - ground.position.y};
    return {glm::dot(d, ground.left()), p.y, glm::dot(d, ground.forward())};
}

}  // namespace

ClipJoints clipJoints(const Clip& clip, const Skeleton& skeleton) {
    ClipJoints out;
    out.reserve(clip.frames.size());
    for (const Pose& pose : clip.frames) {
        const PartTransforms t = forwardKinematics(skeleton, pose);
        std::array<glm::vec3, kBodyPartCount> joints{};
        for (std::size_t p = 0; p < kBodyPartCount; ++p) {
            joints[p] = t[p].position;
        }
        out.push_back(joints);
    }
    return out;
}

WindowGap windowGap(const Clip& a, const ClipJoints& ja, int x, const Clip& b, const ClipJoints& jb,
                    int y, int n) {
    WindowGap gap;
    const Placement& ga = a.ground[static_cast<std::size_t>(x)];
    const Placement& gb = b.ground[static_cast<std::size_t>(y)];
    for (int k = 0; k < n; ++k) {
        const auto& pa = ja[static_cast<std::size_t>(x + k)];
        const auto& pb = jb[static_cast<std::size_t>(y + k)];
        for (std::size_t p = 0; p < kBodyPartCount; ++p) {
            gap.joint_m =
                std::max(gap.joint_m, glm::distance(onGround(ga, pa[p]), onGround(gb, pb[p])));
        }
    }
    const Pose& fa = a.frames[static_cast<std::size_t>(x)];
    const Pose& fb = b.frames[static_cast<std::size_t>(y)];
    gap.root_m = glm::distance(onGround(ga, fa.root), onGround(gb, fb.root));
    const glm::quat qa = yawRotation(-ga.yaw) * fa.rotations[0];
    const glm::quat qb = yawRotation(-gb.yaw) * fb.rotations[0];
    const float dot = std::min(1.0f, std::fabs(glm::dot(qa, qb)));
    gap.turn_deg = 2.0f * std::acos(dot) * kDegreesPerRadian;
    return gap;
}

}  // namespace feint::motion
