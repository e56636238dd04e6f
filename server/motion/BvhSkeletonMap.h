#pragma once

#include "motion/BodyPart.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>

namespace feint::motion {

/// Which BVH joint drives one of our body parts.
struct BvhPartMapping {
    /// The BVH joint whose global orientation becomes the part's.
    std::string joint;
    /// Optional: a descendant joint (or "<joint>/End Site") such that joint -> tip is the
    /// BVH's bone for this part. When set, the BVH rest pose's bone direction is aligned with
    /// our rest pose's (see BvhRetargeter); when empty, the two rest frames are taken as equal.
    std::string tip;
};

/// A name map for one release of a BVH database (scenarios/motions/bvh-maps/*.json, against
/// bvh-map.schema.json): its unit and a joint for each of our 16 parts.
struct BvhSkeletonMap {
    std::string name;                                    ///< e.g. "cmu-3dsmax"
    std::string description;                             ///< what release it is for
    double units_to_metres = 1.0;                        ///< metres per BVH length unit
    std::array<BvhPartMapping, kBodyPartCount> parts{};  ///< by BodyPart index
};

/// Validates (schema, then semantics) and builds a map; errors (BvhError) start with `origin`
/// and name the part and field.
BvhSkeletonMap parseBvhSkeletonMap(const nlohmann::json& document, const std::string& origin);

/// Reads a map file (see parseBvhSkeletonMap).
BvhSkeletonMap loadBvhSkeletonMap(const std::string& path);

}  // namespace feint::motion
