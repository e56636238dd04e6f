// How often an avatar is posed, by its distance from the camera. On screen an avatar's size,
// and how far its limbs move in a frame, shrink with its distance, so the frames between two
// poses double with each doubling of the distance: every frame within 10 m, every 2nd frame
// from 10 m, every 4th from 20 m, every 8th from 40 m on. Staggered by slot, so that each frame
// poses about the same share of a far crowd. An avatar not posed in a frame keeps its last pose.

/** Within this distance (metres) an avatar is posed every frame; the interval doubles at each doubling of it. */
export const EVERY_FRAME_WITHIN_M = 10;
/** The longest interval, in frames (reached at 4 x EVERY_FRAME_WITHIN_M). */
export const MAX_POSE_INTERVAL = 8;

/** Frames between two poses of an avatar at distanceM from the camera: 1, 2, 4 or 8. */
export function poseInterval(distanceM) {
  let interval = 1;
  // NaN (an avatar never posed) fails every comparison: posed every frame.
  for (let reach = EVERY_FRAME_WITHIN_M; distanceM >= reach && interval < MAX_POSE_INTERVAL; reach *= 2) interval *= 2;
  return interval;
}

/** Whether the avatar in `slot` is posed in frame number `frame` at the given interval (a power of 2). */
export function isPoseDue(frame, slot, interval) {
  return ((frame + slot) & (interval - 1)) === 0;
}
