#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "motion/Pose.h"
#include "motion/Skeleton.h"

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
///       b   = blendPoses(prv, cur, f / n)                 root lerped, rotations slerped
///       g   = min(0, lowestPoint(prv), lowestPoint(cur))
///       if lowestPoint(b) < g: b.root.y += g - lowestPoint(b)   lifted onto the ground
///       return b
///   return cur
///
/// sampleClip clamps the frame to the clip and interpolates between neighbouring frames, so
/// the pose is continuous in time: the previous clip's weight falls linearly from 1 at the
/// current clip's frame 0 (the previous clip's frame frames-n) to 0 at its frame n.
/// Segments whose clip the library does not hold give the rest pose at their placement. A blend
/// of two poses that stand on the ground can reach below it (legs swung from one foot's stance
/// to the other's pass through angles neither had, as the thesis' 1 -> 3 does by 7.6 cm): it is
/// lifted so that its lowest part box touches the ground (or reaches no deeper than the deeper
/// of the two poses, for clips that reach below it themselves).
Pose segmentPose(const MotionLibrary& library, const MotionSegment& current,
                 const MotionSegment* previous, double time_s);

/// The lowest point of a pose's 16 part boxes (the world y of the lowest corner of their
/// axis-aligned bounds, partBoxes).
float lowestPoint(const Skeleton& skeleton, const Pose& pose);

/// The segment that follows `segment` with clip `next`: it starts when `segment`'s blend
/// window opens (MotionLibrary::advanceSeconds) where and facing the way `segment` then
/// stands (MotionLibrary::successorPlacement).
MotionSegment followingSegment(const MotionLibrary& library, const MotionSegment& segment,
                               int next);

}  // namespace feint::motion
