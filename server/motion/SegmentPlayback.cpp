#include "motion/SegmentPlayback.h"

#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <algorithm>
#include <limits>

namespace feint::motion {
namespace {

Pose placedSample(const MotionLibrary& library, const MotionSegment& segment, double time_s) {
    if (!library.hasClip(segment.clip)) {
        Pose rest;
        rest.root.y = library.skeleton().standing_root_height;
        return placePose(segment.placement, rest);
    }
    const double frame = (time_s - segment.start_time_s) * library.fps();
    return placePose(segment.placement, sampleClip(library.clip(segment.clip), frame));
}

}  // namespace

float lowestPoint(const Skeleton& skeleton, const Pose& pose) {
    float lowest = std::numeric_limits<float>::infinity();
    for (const Aabb& box : partBoxes(skeleton, forwardKinematics(skeleton, pose))) {
        lowest = std::min(lowest, box.min.y);
    }
    return lowest;
}

Pose segmentPose(const MotionLibrary& library, const MotionSegment& current,
                 const MotionSegment* previous, double time_s) {
    const double f = (time_s - current.start_time_s) * library.fps();
    if (previous != nullptr && f < 0.0) {
        return placedSample(library, *previous, time_s);
    }
    const Pose cur = placedSample(library, current, time_s);
    const double n = library.blendFrames();
    // A clip going on plays the same frames as the one before: nothing to blend (and blending
    // would hold the previous piece's last frame for the blend's final part of a frame).
    if (previous == nullptr || f >= n ||
        (library.hasClip(previous->clip) && library.clip(previous->clip).goes_on == current.clip)) {
        return cur;
    }
    const Pose prv = placedSample(library, *previous, time_s);
    Pose blend = blendPoses(prv, cur, static_cast<float>(f / n));
    // Legs swung between two poses can reach below the ground that both stood on: lifted back
    // to it (or to the lower of the two, where one already reached below it).
    const Skeleton& skeleton = library.skeleton();
    const float floor = std::min({0.0f, lowestPoint(skeleton, prv), lowestPoint(skeleton, cur)});
    const float lowest = lowestPoint(skeleton, blend);
    if (lowest < floor) {
        blend.root.y += floor - lowest;
    }
    return blend;
}

MotionSegment followingSegment(const MotionLibrary& library, const MotionSegment& segment,
                               int next) {
    MotionSegment out;
    out.clip = next;
    out.start_time_s = segment.start_time_s + library.advanceSeconds(segment.clip);
    out.placement = segment.placement.compose(library.successorPlacement(segment.clip));
    return out;
}

}  // namespace feint::motion
