#include "motion/synth/PoseRig.h"

#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion::synth {
namespace {

constexpr std::array<BodyPart, 2> kUpperArm = {BodyPart::UpperArmLeft, BodyPart::UpperArmRight};
constexpr std::array<BodyPart, 2> kForearm = {BodyPart::ForearmLeft, BodyPart::ForearmRight};
constexpr std::array<BodyPart, 2> kHand = {BodyPart::HandLeft, BodyPart::HandRight};
constexpr std::array<BodyPart, 2> kThigh = {BodyPart::ThighLeft, BodyPart::ThighRight};
constexpr std::array<BodyPart, 2> kShin = {BodyPart::ShinLeft, BodyPart::ShinRight};
constexpr std::array<BodyPart, 2> kFoot = {BodyPart::FootLeft, BodyPart::FootRight};

glm::quat aboutY(float radians) {
    return glm::angleAxis(radians, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::quat frameOf(const glm::vec3& hinge, const glm::vec3& bone_dir) {
    // A bone's local -Y runs along the bone, +X is its hinge axis.
    const glm::vec3 y = -bone_dir;
    const glm::vec3 z = glm::cross(hinge, y);
    return glm::normalize(glm::quat_cast(glm::mat3(hinge, y, z)));
}

glm::vec3 perpendicular(const glm::vec3& v, const glm::vec3& u) {
    glm::vec3 w = v - glm::dot(v, u) * u;
    const float len = glm::length(w);
    if (len < 1e-4f) {
        // The hint runs along the limb: any direction across it will do.
        w = std::fabs(u.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
        w = w - glm::dot(w, u) * u;
        return glm::normalize(w);
    }
    return w / len;
}

struct TwoBone {
    glm::quat first;
    glm::quat second;
};

// leg: the hinge is (hint x limb), which keeps a knee's +X to the figure's left when it points
// forward; arms bend the other way round so the hinge flips.
TwoBone solve(const glm::vec3& base, const LimbGoal& goal, float l1, float l2, bool leg) {
    if (goal.aim_middle) {
        const glm::vec3 t = glm::normalize(goal.bend_point - base);
        const glm::vec3 knee = base + l1 * t;
        const glm::vec3 s = glm::normalize(goal.target - knee);
        glm::vec3 hinge = glm::cross(t, s);
        if (glm::length(hinge) < 1e-4f) {
            hinge = glm::cross(perpendicular(goal.bend_hint, t), t);
        }
        hinge = glm::normalize(hinge);
        return {frameOf(hinge, t), frameOf(hinge, s)};
    }
    glm::vec3 to = goal.target - base;
    float d = glm::length(to);
    const glm::vec3 u = d > 1e-6f ? to / d : glm::vec3(0.0f, -1.0f, 0.0f);
    d = std::clamp(d, std::fabs(l1 - l2) + 1e-3f, l1 + l2 - 1e-4f);
    const glm::vec3 w = perpendicular(goal.bend_hint, u);
    const float cos_a = std::clamp((l1 * l1 + d * d - l2 * l2) / (2.0f * l1 * d), -1.0f, 1.0f);
    const float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
    const glm::vec3 t = cos_a * u + sin_a * w;
    const glm::vec3 s = glm::normalize(base + d * u - (base + l1 * t));
    const glm::vec3 hinge = glm::normalize(leg ? glm::cross(w, u) : glm::cross(u, w));
    return {frameOf(hinge, t), frameOf(hinge, s)};
}

float boneLength(const Skeleton& s, BodyPart child) {
    return glm::length(s.parts[index(child)].joint_offset);
}

}  // namespace

glm::quat pitchRotation(float radians) {
    return glm::angleAxis(radians, glm::vec3(1.0f, 0.0f, 0.0f));
}

glm::quat rollRotation(float radians) {
    return glm::angleAxis(radians, glm::vec3(0.0f, 0.0f, 1.0f));
}

PoseRig::PoseRig(const Skeleton& skeleton)
    : m_skeleton(skeleton),
      m_thigh(boneLength(skeleton, BodyPart::ShinLeft)),
      m_shin(boneLength(skeleton, BodyPart::FootLeft)),
      m_upper_arm(boneLength(skeleton, BodyPart::ForearmLeft)),
      m_forearm(boneLength(skeleton, BodyPart::HandLeft)) {}

glm::quat PoseRig::pelvisRotation(const BodyState& state) {
    return glm::normalize(yawRotation(state.yaw) * pitchRotation(state.pitch) *
                          rollRotation(-state.roll));
}

glm::vec3 PoseRig::hipPosition(const glm::vec3& root, const glm::quat& pelvis, int side) const {
    return root +
           pelvis * m_skeleton.parts[index(kThigh[static_cast<std::size_t>(side)])].joint_offset;
}

Pose PoseRig::build(const BodyState& state) const {
    Pose pose;
    pose.root = state.root;
    pose.rotations[index(BodyPart::Pelvis)] = pelvisRotation(state);
    pose.rotations[index(BodyPart::Abdomen)] = pitchRotation(state.abdomen_pitch);
    pose.rotations[index(BodyPart::Chest)] =
        glm::normalize(aboutY(state.chest_yaw) * pitchRotation(state.chest_pitch) *
                       rollRotation(-state.chest_roll));
    pose.rotations[index(BodyPart::Head)] =
        glm::normalize(aboutY(state.head_yaw) * pitchRotation(state.head_pitch));
    for (std::size_t side = 0; side < 2; ++side) {
        const float sign = side == 0 ? 1.0f : -1.0f;
        const LimbGoal& arm = state.arms[side];
        pose.rotations[index(kUpperArm[side])] = glm::normalize(
            rollRotation(sign * arm.spread) * pitchRotation(-arm.swing) * aboutY(sign * arm.twist));
        pose.rotations[index(kForearm[side])] = pitchRotation(-arm.bend);
        pose.rotations[index(kHand[side])] = pitchRotation(-arm.end_pitch);
        const LimbGoal& leg = state.legs[side];
        pose.rotations[index(kThigh[side])] = glm::normalize(
            rollRotation(sign * leg.spread) * pitchRotation(-leg.swing) * aboutY(sign * leg.twist));
        pose.rotations[index(kShin[side])] = pitchRotation(leg.bend);
        pose.rotations[index(kFoot[side])] = pitchRotation(leg.end_pitch);
    }
    // Target-driven limbs hang off the pelvis (legs) and the chest (arms), which the angles
    // above already fix.
    const PartTransforms fk = forwardKinematics(m_skeleton, pose);
    for (std::size_t side = 0; side < 2; ++side) {
        const LimbGoal& leg = state.legs[side];
        if (leg.use_target) {
            const glm::quat parent = fk[index(BodyPart::Pelvis)].rotation;
            const glm::vec3 hip = fk[index(kThigh[side])].position;
            const TwoBone b = solve(hip, leg, m_thigh, m_shin, true);
            pose.rotations[index(kThigh[side])] = glm::normalize(glm::inverse(parent) * b.first);
            pose.rotations[index(kShin[side])] = glm::normalize(glm::inverse(b.first) * b.second);
            pose.rotations[index(kFoot[side])] =
                glm::normalize(glm::inverse(b.second) * leg.end_rotation);
        }
        const LimbGoal& arm = state.arms[side];
        if (arm.use_target) {
            const glm::quat parent = fk[index(BodyPart::Chest)].rotation;
            const glm::vec3 shoulder = fk[index(kUpperArm[side])].position;
            const TwoBone b = solve(shoulder, arm, m_upper_arm, m_forearm, false);
            pose.rotations[index(kUpperArm[side])] = glm::normalize(glm::inverse(parent) * b.first);
            pose.rotations[index(kForearm[side])] =
                glm::normalize(glm::inverse(b.first) * b.second);
            pose.rotations[index(kHand[side])] =
                glm::normalize(glm::inverse(b.second) * arm.end_rotation);
        }
    }
    return pose;
}

float PoseRig::lowestPoint(const Pose& pose) const {
    const PartBoxes boxes = partBoxes(m_skeleton, forwardKinematics(m_skeleton, pose));
    float lowest = boxes[0].min.y;
    for (const Aabb& box : boxes) {
        lowest = std::min(lowest, box.min.y);
    }
    return lowest;
}

Pose PoseRig::grounded(Pose pose) const {
    pose.root.y -= lowestPoint(pose);
    return pose;
}

}  // namespace feint::motion::synth
