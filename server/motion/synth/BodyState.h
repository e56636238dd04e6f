#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace feint::motion::synth {

/// What one limb (an arm or a leg) should do in a frame: either joint angles, or a target for
/// its end joint (ankle or wrist) reached by two-bone inverse kinematics.
struct LimbGoal {
    /// True: reach `target` with the end joint and give the end part `end_rotation`;
    /// false: use the angles below.
    bool use_target = false;
    glm::vec3 target{0.0f};                          ///< end joint position, clip frame (metres)
    glm::quat end_rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< foot/hand rotation, clip frame
    glm::vec3 bend_hint{0.0f, 0.0f, 1.0f};           ///< where the knee points (legs), clip frame
    /// True: the knee/elbow goes to `bend_point` exactly along the first bone's direction and
    /// the second bone aims at `target` (kneeling on a planted knee).
    bool aim_middle = false;
    glm::vec3 bend_point{0.0f};  ///< the planted knee, clip frame (metres)

    float swing = 0.0f;      ///< flexion about the lateral axis, positive forward (radians)
    float spread = 0.0f;     ///< abduction, positive away from the body (radians)
    float twist = 0.0f;      ///< rotation about the limb's long axis (radians)
    float bend = 0.0f;       ///< knee or elbow flexion, positive (radians)
    float end_pitch = 0.0f;  ///< foot or hand pitch relative to the second bone (radians)
};

/// A frame of a synthesized clip, before it becomes a Pose: the root, the trunk's angles and
/// each limb's goal. Index 0 of `arms` and `legs` is the figure's left, 1 its right.
struct BodyState {
    glm::vec3 root{0.0f, 0.945f, 0.0f};  ///< pelvis joint, clip frame (metres)
    float yaw = 0.0f;                    ///< heading (radians, positive turns left)
    float pitch = 0.0f;                  ///< pelvis pitch, positive leans forward (radians)
    float roll = 0.0f;                   ///< pelvis roll, positive lowers the left (radians)
    float abdomen_pitch = 0.0f;          ///< forward bend of the abdomen (radians)
    float chest_pitch = 0.0f;            ///< forward bend of the chest (radians)
    float chest_yaw = 0.0f;              ///< chest twist, positive to the left (radians)
    float chest_roll = 0.0f;             ///< chest side bend (radians)
    float head_pitch = 0.0f;             ///< head nod, positive looks down (radians)
    float head_yaw = 0.0f;               ///< head turn, positive to the left (radians)
    std::array<LimbGoal, 2> arms{};
    std::array<LimbGoal, 2> legs{};
};

}  // namespace feint::motion::synth
