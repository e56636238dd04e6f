#pragma once

#include "motion/Placement.h"
#include "world/ClipVolumes.h"
#include "world/NearbyObstacles.h"
#include "world/Scene.h"

#include <optional>

namespace feint::world {

/// The avatar against the scene, frame by frame: the first frame in [frame_begin, frame_end)
/// of a clip instance starting at start_time_s (frame f plays at start + f / fps) at which any
/// of its 16 part boxes overlaps a static box, a moving box anywhere it goes while that frame is
/// held (from the frame's time to the next frame's: MovingObject::overlapsDuring), or leaves the
/// field's bounds; nullopt when every frame is clear. Early rejects (clip bound against the
/// broadphase and the moving objects' swept bounds, then each frame's bound) come first; the
/// result is identical to firstCollidingFrameBruteForce. Safe to call from many threads.
std::optional<int> firstCollidingFrame(const Scene& scene, const ClipVolumes& volumes, int clip,
                                       const motion::Placement& placement, double start_time_s,
                                       int frame_begin, int frame_end);

/// The same answer for a clip instance whose bound (ClipVolumes::clipBox over the frames)
/// lies within the region `near` was gathered for: the broadphase query is not repeated, so the
/// successors of one tree node share one (the caller keeps to the region; the answer for an
/// instance reaching out of it could miss obstacles).
std::optional<int> firstCollidingFrame(const Scene& scene, const ClipVolumes& volumes,
                                       const NearbyObstacles& near, int clip,
                                       const motion::PlacementTransform& placement,
                                       double start_time_s, int frame_begin, int frame_end);

/// The same answer by the plain method: every part box of every frame against every box of the
/// scene. The reference for tests and benchmarks.
std::optional<int> firstCollidingFrameBruteForce(const Scene& scene, const ClipVolumes& volumes,
                                                 int clip, const motion::Placement& placement,
                                                 double start_time_s, int frame_begin,
                                                 int frame_end);

}  // namespace feint::world
