#pragma once

#include "motion/BvhFile.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace feint::motion {

/// Every joint's global transform in one frame of a BVH file (file units, the file's axes).
struct BvhGlobalPose {
    std::vector<glm::dvec3> positions;  ///< joint positions, index as BvhFile::joints
    std::vector<glm::dquat> rotations;  ///< joint orientations (the frame its children hang in)
};

/// The rotation of one joint's channels in one frame: the product of the listed rotations in
/// file order (for "Zrotation Yrotation Xrotation": Rz * Ry * Rx), angles in degrees.
glm::dquat bvhJointRotation(const BvhJoint& joint, const double* frame_values);

/// The global pose of a frame: position = parent position + parent rotation * (OFFSET +
/// position channels); rotation = parent rotation * channel rotation.
BvhGlobalPose bvhFramePose(const BvhFile& file, int frame);

/// The rest pose: every channel zero (only the OFFSETs).
BvhGlobalPose bvhRestPose(const BvhFile& file);

}  // namespace feint::motion
