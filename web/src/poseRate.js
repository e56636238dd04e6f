// How often an avatar is posed, by its distance from the camera: near avatars every frame,
// farther ones every 2nd or 4th frame, staggered by slot so that each frame poses about the
// same share of a far crowd. An avatar not posed in a frame keeps the pose it was drawn with.

/** Up to this distance (metres) an avatar is posed every frame. */
export const EVERY_FRAME_WITHIN_M = 25;
/** Up to this distance (metres) every 2nd frame; beyond it every 4th. */
export const EVERY_2ND_FRAME_WITHIN_M = 50;

/** Frames between two poses of an avatar at distanceM from the camera: 1, 2 or 4. */
export function poseInterval(distanceM) {
  if (!(distanceM >= EVERY_FRAME_WITHIN_M)) return 1;  // NaN (never posed) counts as near
  return distanceM < EVERY_2ND_FRAME_WITHIN_M ? 2 : 4;
}

/** Whether the avatar in `slot` is posed in frame number `frame` at the given interval. */
export function isPoseDue(frame, slot, interval) {
  return ((frame + slot) & (interval - 1)) === 0;
}
