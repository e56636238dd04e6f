#pragma once

#include "motion/BodyPart.h"

#include <glm/vec3.hpp>

#include <array>

namespace feint::motion {

/// One body part of the articulated figure: its joint, relative to its parent's joint, and its
/// collision box, relative to its own joint. All in the rest pose (standing upright, arms down,
/// facing +Z, the figure's left on +X), in metres.
struct PartDefinition {
    int parent = -1;               ///< index of the parent part; -1 for the pelvis (the root)
    glm::vec3 joint_offset{0.0f};  ///< joint position in the parent's frame
    glm::vec3 box_center{0.0f};    ///< box center in this part's frame
    glm::vec3 box_half{0.0f};      ///< box half extents in this part's frame
};

/// The articulated figure of an adult of about 1.75 m: 16 parts in a tree rooted at the pelvis.
/// Parents always come before their children in index order.
struct Skeleton {
    std::array<PartDefinition, kBodyPartCount> parts{};

    /// Height of the pelvis joint above the ground when standing in the rest pose (metres).
    float standing_root_height = 0.0f;

    /// The figure every clip of the default library is made for.
    static const Skeleton& standard();
};

}  // namespace feint::motion
