#pragma once

#include "motion/BvhFile.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/Pose.h"
#include "motion/Skeleton.h"

#include <glm/gtc/quaternion.hpp>

#include <array>
#include <string>

namespace feint::motion {

/// Maps the frames of one BVH file onto our skeleton's 16 parts through a name map.
///
/// Each part takes the global orientation of its BVH joint, corrected by the rest poses:
/// part global = G_joint * A_part, where A_part is the shortest rotation that turns the part's
/// rest direction in our skeleton (towards its first child's joint; a leaf's box center) into
/// the BVH bone joint -> tip in the file's rest pose (all channels zero). So every mapped bone
/// points where the captured bone points, whatever the two figures' proportions and rest poses
/// (the CMU legs, spread 20 degrees at rest, come out straight under the hips when the actor's
/// are). Parts without a tip take A = identity (the two rest frames agree). Local rotations
/// are then parent^-1 * part, as Pose wants. Both figures are Y up, facing +Z, left on +X.
///
/// The root is the pelvis joint's BVH position times `rootScale()` (metres per file unit,
/// optionally times our leg length over theirs).
class BvhRetargeter {
  public:
    /// Resolves every mapped joint; throws BvhError (naming `origin`, the part and the joint)
    /// when one is missing, a tip is not below its joint, or a bone has no length.
    /// `units_to_metres` overrides the map's when positive; `scale_to_figure` multiplies the
    /// root by our thigh + shin length over theirs (needs tips on thigh_left and shin_left).
    BvhRetargeter(const BvhFile& file, const BvhSkeletonMap& map, const std::string& origin,
                  double units_to_metres = 0.0, bool scale_to_figure = false);

    /// Our pose for one source frame, in the file's world frame (metres).
    Pose pose(int frame) const;

    /// Metres of our root per BVH unit of theirs.
    double rootScale() const { return m_root_scale; }

  private:
    const BvhFile& m_file;
    const Skeleton& m_skeleton;
    std::array<int, kBodyPartCount> m_joint{};
    std::array<glm::dquat, kBodyPartCount> m_align{};
    double m_root_scale = 1.0;
};

}  // namespace feint::motion
