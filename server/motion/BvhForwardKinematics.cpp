#include "motion/BvhForwardKinematics.h"

#include <cmath>

namespace feint::motion {
namespace {

BvhGlobalPose globalPose(const BvhFile& file, const double* values) {
    BvhGlobalPose pose;
    const std::size_t n = file.joints.size();
    pose.positions.resize(n);
    pose.rotations.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        const BvhJoint& joint = file.joints[j];
        glm::dvec3 local = joint.offset;
        glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
        if (values != nullptr) {
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                const double v = values[joint.first_channel + static_cast<int>(c)];
                switch (joint.channels[c]) {
                    case BvhChannel::Xposition:
                        local.x += v;
                        break;
                    case BvhChannel::Yposition:
                        local.y += v;
                        break;
                    case BvhChannel::Zposition:
                        local.z += v;
                        break;
                    default:
                        break;
                }
            }
            rotation = bvhJointRotation(joint, values);
        }
        if (joint.parent < 0) {
            pose.positions[j] = local;
            pose.rotations[j] = rotation;
        } else {
            const std::size_t p = static_cast<std::size_t>(joint.parent);
            pose.positions[j] = pose.positions[p] + pose.rotations[p] * local;
            pose.rotations[j] = glm::normalize(pose.rotations[p] * rotation);
        }
    }
    return pose;
}

}  // namespace

glm::dquat bvhJointRotation(const BvhJoint& joint, const double* frame_values) {
    constexpr double kDegrees = 3.14159265358979323846 / 180.0;
    glm::dquat q(1.0, 0.0, 0.0, 0.0);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        const double angle = frame_values[joint.first_channel + static_cast<int>(c)] * kDegrees;
        switch (joint.channels[c]) {
            case BvhChannel::Xrotation:
                q = q * glm::angleAxis(angle, glm::dvec3(1, 0, 0));
                break;
            case BvhChannel::Yrotation:
                q = q * glm::angleAxis(angle, glm::dvec3(0, 1, 0));
                break;
            case BvhChannel::Zrotation:
                q = q * glm::angleAxis(angle, glm::dvec3(0, 0, 1));
                break;
            default:
                break;
        }
    }
    return q;
}

BvhGlobalPose bvhFramePose(const BvhFile& file, int frame) {
    return globalPose(file, file.frame(frame));
}

BvhGlobalPose bvhRestPose(const BvhFile& file) {
    return globalPose(file, nullptr);
}

}  // namespace feint::motion
