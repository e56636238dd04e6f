#pragma once

#include "motion/Pose.h"
#include "motion/Skeleton.h"
#include "motion/synth/BodyState.h"

namespace feint::motion::synth {

/// Height of the ankle joint above the sole of a level foot (metres).
inline constexpr float kAnkleHeight = 0.07f;

/// Turns BodyStates into Poses of the standard skeleton: trunk and angle-driven limbs
/// directly, target-driven limbs by two-bone inverse kinematics (knees bend forward, elbows
/// backward).
class PoseRig {
  public:
    /// A rig for a skeleton (the standard one by default).
    explicit PoseRig(const Skeleton& skeleton = Skeleton::standard());

    /// The pose of a body state.
    Pose build(const BodyState& state) const;

    /// The lowest point of any of the pose's 16 boxes (metres).
    float lowestPoint(const Pose& pose) const;

    /// The same pose moved vertically so that its lowest box touches the ground (y = 0).
    Pose grounded(Pose pose) const;

    /// Where a hip joint is for a root position and pelvis orientation (side 0 left, 1 right).
    glm::vec3 hipPosition(const glm::vec3& root, const glm::quat& pelvis, int side) const;

    /// The pelvis orientation of a body state.
    static glm::quat pelvisRotation(const BodyState& state);

    /// Thigh plus shin length (metres).
    float legLength() const { return m_thigh + m_shin; }

    /// The skeleton posed.
    const Skeleton& skeleton() const { return m_skeleton; }

  private:
    const Skeleton& m_skeleton;
    float m_thigh;
    float m_shin;
    float m_upper_arm;
    float m_forearm;
};

/// Rotation about the figure's lateral (+X) axis; positive turns +Y toward +Z.
glm::quat pitchRotation(float radians);
/// Rotation about +Z; positive turns +X toward +Y.
glm::quat rollRotation(float radians);

}  // namespace feint::motion::synth
