#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "motion/Pose.h"

namespace feint::motion {

/// The world pose of an avatar at simulation time `time_s` (seconds), given the segment it
/// plays now and, if any, the one before it. Exactly:
///
///   fps = library.fps(), n = library.blendFrames()
///   f   = (time_s - current.start_time_s) * fps          frames into the current clip
///   if previous and f < 0: the previous segment alone, at its own frame
///   cur = placePose(current.placement, sampleClip(current clip, f))
///   if previous and f < n and current.clip is not previous clip's goes_on:
///       fp  = (time_s - previous.start_time_s) * fps      frames into the previous clip
///       prv = placePose(previous.placement, sampleClip(previous clip, fp))
///       return blendPoses(prv, cur, f / n)                root lerped, rotations slerped
///   return cur
///
/// sampleClip clamps the frame to the clip and interpolates between neighbouring frames, so
/// the pose is continuous in time: the previous clip's weight falls linearly from 1 at the
/// current clip's frame 0 (the previous clip's frame frames-n) to 0 at its frame n.
/// Segments whose clip the library does not hold give the rest pose at their placement.
Pose segmentPose(const MotionLibrary& library, const MotionSegment& current,
                 const MotionSegment* previous, double time_s);

/// The segment that follows `segment` with clip `next`: it starts when `segment`'s blend
/// window opens (MotionLibrary::advanceSeconds) where and facing the way `segment` then
/// stands (MotionLibrary::successorPlacement).
MotionSegment followingSegment(const MotionLibrary& library, const MotionSegment& segment,
                               int next);

}  // namespace feint::motion
