#pragma once

#include "protocol/WireTypes.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace feint::protocol {

/// One avatar's sampled pose: the root (pelvis joint) position and every part's rotation
/// relative to its parent, `rotations[0]` (pelvis) being the root orientation in the world.
/// Part positions follow by forward kinematics over the standard skeleton (fixed bone lengths).
struct AvatarPose {
    AvatarId avatar = 0;                            ///< whose pose
    glm::vec3 root_m{0.0f};                         ///< pelvis joint in the world (metres)
    std::array<glm::quat, kPartCount> rotations{};  ///< unit quaternions, by part index
};

/// A sampled-pose snapshot of several avatars at one time: one binary frame.
struct PoseSnapshot {
    std::uint32_t time_ms = 0;        ///< room clock of the sample (milliseconds)
    glm::vec3 bounds_min_m{-50.0f};   ///< quantization box, low corner (metres)
    glm::vec3 bounds_max_m{50.0f};    ///< quantization box, high corner (metres)
    std::vector<AvatarPose> avatars;  ///< the avatars sampled
};

}  // namespace feint::protocol
