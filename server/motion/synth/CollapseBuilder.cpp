#include "motion/synth/CollapseBuilder.h"

#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"
#include "motion/synth/Curves.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace feint::motion::synth {
namespace {

constexpr float kRootHeight = 0.9f;  // pelvis joint before grounding (metres)
constexpr double kStart = 3.0;       // the first frame the keys move
constexpr double kKneesDown = 19.0;  // the knees are on the floor from here on

constexpr std::array<BodyPart, 2> kFoot = {BodyPart::FootLeft, BodyPart::FootRight};

// Degrees. The legs are keyed as directions in the figure's sagittal plane, measured from
// straight down, forward positive: the thigh's, the shin's and the foot's (0 level, 90 toes
// down, 180 sole up); the joint angles follow. The arms are keyed at the shoulder (forward of
// the chest) and the elbow. All end by kLyingFrame.
struct Keys {
    Track pitch, spine, head_pitch, head_yaw, thigh, shin, foot, leg_spread, shoulder, elbow,
        arm_spread;
};

const Keys& keys() {
    static const Keys k{
        // The pelvis leans a little as the knees buckle, then tips over face down.
        Track{{kStart, 0}, {15, 18}, {kKneesDown, 22}, {27, 50}, {33, 86}, {37, 88}},
        Track{{kStart, 0}, {15, 25}, {kKneesDown, 30}, {27, 18}, {33, 4}, {37, 2}},
        Track{{kStart, 0}, {15, 25}, {21, 30}, {30, 8}, {37, 0}},
        Track{{25, 0}, {35, 70}},
        // Knees forward over the toes and down to the floor, the heels rising until the feet
        // stand on their toes; then the thighs swing back with the body while the shins and
        // feet stay as they landed.
        Track{{kStart, 0}, {15, 38}, {kKneesDown, 4}, {27, -40}, {33, -83}, {37, -86}},
        Track{{kStart, 0}, {13, -45}, {15, -60}, {kKneesDown, -108}},
        Track{{10, 0}, {15, 35}, {kKneesDown, 88}},
        Track{{kStart, 2}, {27, 4}, {37, 8}},
        // The arms hang forward limp and trail beside the body as it falls.
        Track{{kStart, 0}, {15, 30}, {kKneesDown, 45}, {25, 45}, {31, 15}, {37, 3}},
        Track{{kStart, 11}, {15, 20}, {25, 30}, {33, 12}, {37, 4}},
        Track{{kStart, 5}, {kKneesDown, 10}, {31, 20}, {37, 18}},
    };
    return k;
}

glm::vec3 pointOf(const PartTransforms& fk, BodyPart part, const glm::vec3& local) {
    const PartTransform& t = fk[index(part)];
    return t.position + t.rotation * local;
}

// Where the figure stays on the floor while it goes down: between the two toe tips (the
// middles of the soles' front edges), on the ground plane (x, z).
glm::vec2 toes(const Skeleton& skeleton, const Pose& pose) {
    const PartTransforms fk = forwardKinematics(skeleton, pose);
    glm::vec3 sum(0.0f);
    for (BodyPart foot : kFoot) {
        const PartDefinition& def = skeleton.parts[index(foot)];
        sum += pointOf(fk, foot, def.box_center + glm::vec3(0.0f, -def.box_half.y, def.box_half.z));
    }
    return {0.5f * sum.x, 0.5f * sum.z};
}

}  // namespace

CollapseBuilder::CollapseBuilder(const PoseRig& rig, Pose stance)
    : m_rig(rig), m_stance(std::move(stance)) {}

BodyState CollapseBuilder::state(double frame) const {
    const Keys& k = keys();
    const double f = std::min(frame, kLyingFrame);
    const auto at = [f](const Track& track) { return radians(static_cast<float>(track(f))); };
    BodyState s;
    s.root = {0.0f, kRootHeight, 0.0f};
    s.pitch = at(k.pitch);
    s.abdomen_pitch = s.chest_pitch = 0.5f * at(k.spine);
    s.head_pitch = at(k.head_pitch);
    s.head_yaw = at(k.head_yaw);
    for (std::size_t side = 0; side < 2; ++side) {
        // thigh = swing - pitch, shin = thigh - bend, foot = -shin + end_pitch (PoseRig).
        LimbGoal& leg = s.legs[side];
        const float thigh = at(k.thigh);
        const float shin = at(k.shin);
        leg.swing = thigh + s.pitch;
        leg.bend = thigh - shin;
        leg.end_pitch = at(k.foot) + shin;
        leg.spread = at(k.leg_spread);
        LimbGoal& arm = s.arms[side];
        arm.swing = at(k.shoulder);
        arm.bend = at(k.elbow);
        arm.spread = at(k.arm_spread);
    }
    return s;
}

Pose CollapseBuilder::body(double frame) const {
    const Skeleton& skeleton = m_rig.skeleton();
    Pose pose = m_rig.build(state(frame));
    // The toes stay where they stood: the heels rise over them, and once the knees are down
    // the shins and feet keep their angles, so the knees stay where they landed too.
    const glm::vec2 shift = toes(skeleton, m_stance) - toes(skeleton, pose);
    pose.root.x += shift.x;
    pose.root.z += shift.y;
    return m_rig.grounded(pose);
}

Pose CollapseBuilder::pose(double frame) const {
    const double in = ease(frame, kStart - 1.0, kStart + 6.0);
    if (in <= 0.0) {
        return m_stance;
    }
    const Pose b = body(std::min(frame, kLyingFrame));
    if (in >= 1.0) {
        return b;
    }
    return m_rig.grounded(blendPoses(m_stance, b, static_cast<float>(in)));
}

}  // namespace feint::motion::synth
