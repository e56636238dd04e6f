#include "motion/synth/GaitBuilder.h"

#include "motion/PlacedPose.h"
#include "motion/synth/Curves.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion::synth {
namespace {

// A soft minimum (within a few millimetres of the true one) so the root does not kink where
// the binding constraint changes.
float softMin(const float* values, int count) {
    constexpr float k = 0.004f;
    float m = values[0];
    for (int i = 1; i < count; ++i) {
        m = std::min(m, values[i]);
    }
    float sum = 0.0f;
    for (int i = 0; i < count; ++i) {
        sum += std::exp(-(values[i] - m) / k);
    }
    return m - k * std::log(sum);
}

}  // namespace

GaitBuilder::GaitBuilder(const PoseRig& rig, RootPath path, StepPlan left, StepPlan right,
                         GaitStyle style, Extra extra)
    : m_rig(rig),
      m_path(std::move(path)),
      m_feet{std::move(left), std::move(right)},
      m_style(style),
      m_extra(std::move(extra)) {}

BodyState GaitBuilder::state(double frame) const {
    BodyState s;
    const glm::vec2 p = m_path.position(frame);
    const float yaw = m_path.yaw(frame);
    const glm::vec2 fwd{std::sin(yaw), std::cos(yaw)};
    s.root = {p.x, m_style.root_height_m, p.y};
    s.yaw = yaw;
    const double speed = m_path.speed(frame);
    s.pitch = m_style.lean_at_speed * static_cast<float>(std::min(1.0, speed / m_style.lean_speed));

    float lead[2];
    for (int side = 0; side < 2; ++side) {
        const LimbSample foot = m_feet[side].at(frame);
        lead[side] = glm::dot(foot.position - p, fwd);
        LimbGoal& leg = s.legs[static_cast<std::size_t>(side)];
        leg.use_target = true;
        leg.target = {foot.position.x, kAnkleHeight + foot.height, foot.position.y};
        const float toe = -m_style.toe_lift * static_cast<float>(std::sin(kPi * foot.swing));
        leg.end_rotation = glm::normalize(yawRotation(foot.yaw) * pitchRotation(toe));
        // The knee points between where the foot and the body face.
        const float knee_yaw = yaw + 0.5f * wrapAngle(foot.yaw - yaw);
        leg.bend_hint = {std::sin(knee_yaw), 0.0f, std::cos(knee_yaw)};
    }
    for (int side = 0; side < 2; ++side) {
        LimbGoal& arm = s.arms[static_cast<std::size_t>(side)];
        arm.swing = m_style.arm_swing_per_m * lead[1 - side];
        arm.spread = m_style.arm_spread;
        arm.bend = m_style.elbow_bend + 0.5f * std::max(0.0f, arm.swing);
    }
    s.chest_yaw = m_style.chest_twist_per_m * (lead[0] - lead[1]);
    s.head_yaw = -s.chest_yaw;
    if (m_extra) {
        m_extra(frame, s);
    }
    // Highest root each leg allows: hip within reach of its ankle target.
    const glm::quat pelvis = PoseRig::pelvisRotation(s);
    float heights[3] = {s.root.y, 0.0f, 0.0f};
    for (int side = 0; side < 2; ++side) {
        const glm::vec3 o = m_rig.hipPosition(glm::vec3(0.0f), pelvis, side);
        const glm::vec3& a = s.legs[static_cast<std::size_t>(side)].target;
        const float dx = s.root.x + o.x - a.x;
        const float dz = s.root.z + o.z - a.z;
        const float r = m_style.reach_m;
        const float dh2 = std::min(dx * dx + dz * dz, r * r * 0.98f);
        heights[side + 1] = a.y - o.y + std::sqrt(r * r - dh2);
    }
    s.root.y = softMin(heights, 3);
    return s;
}

}  // namespace feint::motion::synth
