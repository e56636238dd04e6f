#include "motion/BvhRetargeter.h"

#include "motion/BvhError.h"
#include "motion/BvhForwardKinematics.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace feint::motion {
namespace {

/// The shortest rotation taking unit vector a to unit vector b.
glm::dquat shortestArc(const glm::dvec3& a, const glm::dvec3& b) {
    const double d = glm::dot(a, b);
    if (d < -1.0 + 1e-12) {
        // Opposite: half a turn about any axis perpendicular to a.
        glm::dvec3 axis = glm::cross(a, glm::dvec3(1, 0, 0));
        if (glm::length(axis) < 1e-6) {
            axis = glm::cross(a, glm::dvec3(0, 1, 0));
        }
        return glm::angleAxis(3.14159265358979323846, glm::normalize(axis));
    }
    const glm::dvec3 c = glm::cross(a, b);
    return glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
}

/// The rest direction of one of our parts: towards its first child's joint, or for a leaf
/// towards its box center.
glm::dvec3 ourDirection(const Skeleton& skeleton, BodyPart part) {
    for (std::size_t i = index(part) + 1; i < kBodyPartCount; ++i) {
        if (skeleton.parts[i].parent == static_cast<int>(index(part))) {
            return glm::normalize(glm::dvec3(skeleton.parts[i].joint_offset));
        }
    }
    return glm::normalize(glm::dvec3(skeleton.parts[index(part)].box_center));
}

bool isBelow(const BvhFile& file, int joint, int ancestor) {
    for (int j = file.joints[static_cast<std::size_t>(joint)].parent; j >= 0;
         j = file.joints[static_cast<std::size_t>(j)].parent) {
        if (j == ancestor) {
            return true;
        }
    }
    return false;
}

}  // namespace

BvhRetargeter::BvhRetargeter(const BvhFile& file, const BvhSkeletonMap& map,
                             const std::string& origin, double units_to_metres,
                             bool scale_to_figure)
    : m_file(file), m_skeleton(Skeleton::standard()) {
    const BvhGlobalPose rest = bvhRestPose(file);
    std::array<double, kBodyPartCount> bone_length{};
    for (BodyPart part : kAllBodyParts) {
        const std::size_t p = index(part);
        const BvhPartMapping& mapping = map.parts[p];
        const std::string where =
            "map '" + map.name + "', part '" + std::string(bodyPartName(part)) + "'";
        const int joint = file.jointIndex(mapping.joint);
        if (joint < 0) {
            throw BvhError(origin, 0, where + ": joint '" + mapping.joint + "' is not in the file");
        }
        if (file.joints[static_cast<std::size_t>(joint)].end_site) {
            throw BvhError(origin, 0, where + ": joint '" + mapping.joint + "' is an End Site");
        }
        m_joint[p] = joint;
        m_align[p] = glm::dquat(1.0, 0.0, 0.0, 0.0);
        if (mapping.tip.empty()) {
            continue;
        }
        const int tip = file.jointIndex(mapping.tip);
        if (tip < 0) {
            throw BvhError(origin, 0, where + ": tip '" + mapping.tip + "' is not in the file");
        }
        if (!isBelow(file, tip, joint)) {
            throw BvhError(
                origin, 0,
                where + ": tip '" + mapping.tip + "' is not below joint '" + mapping.joint + "'");
        }
        const glm::dvec3 bone = rest.positions[static_cast<std::size_t>(tip)] -
                                rest.positions[static_cast<std::size_t>(joint)];
        bone_length[p] = glm::length(bone);
        if (!(bone_length[p] > 1e-9)) {
            throw BvhError(origin, 0,
                           where + ": bone '" + mapping.joint + "' -> '" + mapping.tip +
                               "' has no length in the rest pose");
        }
        // The rest frames of the file are the world axes (every channel zero), so the bone's
        // rest direction in the joint's frame is its world direction.
        m_align[p] = shortestArc(ourDirection(m_skeleton, part), bone / bone_length[p]);
    }
    m_root_scale = units_to_metres > 0.0 ? units_to_metres : map.units_to_metres;
    if (scale_to_figure) {
        const double theirs =
            bone_length[index(BodyPart::ThighLeft)] + bone_length[index(BodyPart::ShinLeft)];
        if (!(theirs > 0.0)) {
            throw BvhError(origin, 0,
                           "map '" + map.name +
                               "': scaling to our figure needs a 'tip' on thigh_left "
                               "and shin_left");
        }
        const double ours = glm::length(m_skeleton.parts[index(BodyPart::ShinLeft)].joint_offset) +
                            glm::length(m_skeleton.parts[index(BodyPart::FootLeft)].joint_offset);
        // Our metres per their unit: their legs (file units) map onto ours (metres), whatever
        // the file's unit.
        m_root_scale = ours / theirs;
    }
}

Pose BvhRetargeter::pose(int frame) const {
    const BvhGlobalPose global = bvhFramePose(m_file, frame);
    std::array<glm::dquat, kBodyPartCount> world{};
    Pose pose;
    for (std::size_t p = 0; p < kBodyPartCount; ++p) {
        world[p] =
            glm::normalize(global.rotations[static_cast<std::size_t>(m_joint[p])] * m_align[p]);
        const int parent = m_skeleton.parts[p].parent;
        const glm::dquat local =
            parent < 0
                ? world[p]
                : glm::normalize(glm::inverse(world[static_cast<std::size_t>(parent)]) * world[p]);
        pose.rotations[p] = glm::quat(static_cast<float>(local.w), static_cast<float>(local.x),
                                      static_cast<float>(local.y), static_cast<float>(local.z));
    }
    const glm::dvec3 root =
        global.positions[static_cast<std::size_t>(m_joint[index(BodyPart::Pelvis)])] * m_root_scale;
    pose.root = glm::vec3(root);
    return pose;
}

}  // namespace feint::motion
