#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace feint::motion {

/// One shared pose vector: segments played in order, a time, and the 16 part transforms every
/// client must compute for it (protocol/vectors/segment-poses.json).
struct PoseVectorCase {
    std::string name;
    std::vector<MotionSegment> segments;  ///< in order; each follows the one before
    double time_s = 0.0;
};

/// The cases Feint ships: single clips, placed and turned clips, inverse clips, acrobatics,
/// crawling, and times inside blend windows (including the thesis' mismatched 1 -> 3).
std::vector<PoseVectorCase> standardPoseVectorCases(const MotionLibrary& library);

/// The world pose's part transforms for a case: the segment playing at the time is the last
/// one that has started, blended with the one before it (segmentPose), then forward kinematics
/// over the standard skeleton.
nlohmann::json evaluatePoseVector(const MotionLibrary& library, const PoseVectorCase& c);

/// Every case with its expected transforms, as written to segment-poses.json.
nlohmann::json makePoseVectors(const MotionLibrary& library);

}  // namespace feint::motion
