#include "motion/synth/CrawlBuilder.h"

#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"
#include "motion/synth/Curves.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion::synth {
namespace {

constexpr float kRootHeight = 0.50f;    // pelvis joint (metres), before grounding
constexpr float kKneeHeight = 0.05f;    // knee joint above the ground (metres)
constexpr float kWristHeight = 0.04f;   // wrist above the ground, hand flat (metres)
constexpr float kKneeForward = -0.04f;  // knee ahead of the root (metres)
constexpr float kKneeSide = 0.10f;      // knee to the side of the root (metres)
constexpr float kHandSide = 0.21f;      // hand to the side of the root (metres)
constexpr float kHandAhead = 0.02f;     // hand ahead of its shoulder (metres)

BodyState trunk() {
    BodyState s;
    s.root = {0.0f, kRootHeight, 0.0f};
    s.pitch = radians(76.0f);
    s.abdomen_pitch = radians(6.0f);
    s.chest_pitch = radians(6.0f);
    s.head_pitch = radians(-35.0f);
    return s;
}

}  // namespace

CrawlBuilder::CrawlBuilder(const PoseRig& rig, RootPath path, std::array<StepPlan, 4> limbs,
                           Extra extra)
    : m_rig(rig), m_path(std::move(path)), m_limbs(std::move(limbs)), m_extra(std::move(extra)) {}

glm::vec2 CrawlBuilder::restOffset(const PoseRig& rig, CrawlLimb limb) {
    switch (limb) {
        case CrawlLimb::KneeLeft:
            return {kKneeForward, kKneeSide};
        case CrawlLimb::KneeRight:
            return {kKneeForward, -kKneeSide};
        default:
            break;
    }
    const PartTransforms fk = forwardKinematics(rig.skeleton(), rig.build(trunk()));
    const glm::vec3 shoulder = fk[index(BodyPart::UpperArmLeft)].position;
    const float side = limb == CrawlLimb::HandLeft ? kHandSide : -kHandSide;
    return {shoulder.z + kHandAhead, side};
}

glm::vec2 CrawlBuilder::restPosition(const PoseRig& rig, const RootPath& path, double frame,
                                     CrawlLimb limb) {
    const glm::vec2 o = restOffset(rig, limb);
    return path.offset(frame, o.x, o.y);
}

BodyState CrawlBuilder::state(double frame) const {
    BodyState s = trunk();
    const glm::vec2 p = m_path.position(frame);
    s.root.x = p.x;
    s.root.z = p.y;
    s.yaw = m_path.yaw(frame);
    for (int side = 0; side < 2; ++side) {
        const std::size_t i = static_cast<std::size_t>(side);
        const LimbSample hand = m_limbs[i].at(frame);
        LimbGoal& arm = s.arms[i];
        arm.use_target = true;
        arm.target = {hand.position.x, kWristHeight + hand.height, hand.position.y};
        arm.end_rotation =
            glm::normalize(yawRotation(hand.yaw) * pitchRotation(-0.5f * kPi + hand.swing * 0.3f));
        const float out = side == 0 ? 1.0f : -1.0f;
        arm.bend_hint = yawRotation(hand.yaw) * glm::vec3(0.4f * out, 0.0f, -1.0f);

        const LimbSample knee = m_limbs[2 + i].at(frame);
        LimbGoal& leg = s.legs[i];
        const glm::vec3 fwd{std::sin(knee.yaw), 0.0f, std::cos(knee.yaw)};
        leg.use_target = true;
        leg.aim_middle = true;
        leg.bend_point = {knee.position.x, kKneeHeight + knee.height, knee.position.y};
        leg.target =
            leg.bend_point - 0.40f * fwd + glm::vec3(0.0f, 0.01f + 0.5f * knee.height, 0.0f);
        // The top of the foot on the ground, toes pointing back.
        leg.end_rotation = glm::normalize(yawRotation(knee.yaw) * pitchRotation(kPi));
        leg.bend_hint = fwd;
    }
    if (m_extra) {
        m_extra(frame, s);
    }
    // The root as high as lets each thigh reach its knee, so that a planted knee stays on the
    // ground while the hips travel over it.
    const glm::quat pelvis = PoseRig::pelvisRotation(s);
    const float thigh = glm::length(m_rig.skeleton().parts[index(BodyPart::ShinLeft)].joint_offset);
    float root_y = s.root.y + 1.0f;
    for (int side = 0; side < 2; ++side) {
        const glm::vec3 o = m_rig.hipPosition(glm::vec3(0.0f), pelvis, side);
        const glm::vec3& k = s.legs[static_cast<std::size_t>(side)].bend_point;
        const float dx = s.root.x + o.x - k.x;
        const float dz = s.root.z + o.z - k.z;
        const float dh2 = std::min(dx * dx + dz * dz, 0.9f * thigh * thigh);
        root_y = std::min(root_y, k.y + std::sqrt(thigh * thigh - dh2) - o.y);
    }
    // ... and no higher than lets each arm reach its hand.
    BodyState at_origin = s;
    at_origin.root = glm::vec3(0.0f);
    for (LimbGoal& arm : at_origin.arms) {
        arm.use_target = false;
    }
    const PartTransforms fk = forwardKinematics(m_rig.skeleton(), m_rig.build(at_origin));
    const float arm_reach =
        0.995f * (glm::length(m_rig.skeleton().parts[index(BodyPart::ForearmLeft)].joint_offset) +
                  glm::length(m_rig.skeleton().parts[index(BodyPart::HandLeft)].joint_offset));
    for (int side = 0; side < 2; ++side) {
        const glm::vec3 o =
            fk[index(side == 0 ? BodyPart::UpperArmLeft : BodyPart::UpperArmRight)].position;
        const glm::vec3& w = s.arms[static_cast<std::size_t>(side)].target;
        const float dx = s.root.x + o.x - w.x;
        const float dz = s.root.z + o.z - w.z;
        const float dh2 = std::min(dx * dx + dz * dz, 0.9f * arm_reach * arm_reach);
        root_y = std::min(root_y, w.y + std::sqrt(arm_reach * arm_reach - dh2) - o.y);
    }
    s.root.y = root_y;
    return s;
}

Pose CrawlBuilder::pose(double frame) const {
    return m_rig.grounded(m_rig.build(state(frame)));
}

}  // namespace feint::motion::synth
