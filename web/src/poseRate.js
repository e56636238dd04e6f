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

// How finely an avatar is drawn, by its distance from the camera, and whether it is in view.
// Under a software renderer (SwiftShader) every vertex of the draw range is shaded, clipped or
// not, so the crowd draws only the avatars in the camera's view, each with the figure of its
// level: the 16 boxes within the first reach, then 11 boxes (hands and feet folded into the
// forearms and shins, the abdomen into the pelvis), then 6 (one box for the trunk, each leg and
// each arm) from the second reach on. The reaches are the farthest of REACHES_M whose boxes, for
// the avatars in view in the frame before, fit BOX_BUDGET: a few avatars are drawn in full
// wherever they stand, a crowd coarser from nearer. At 640x360 and 70 degrees an avatar 15 m off
// is 31 pixels tall (a hand 3), one 30 m off 15, one 20 m off 23. With the reaches fixed at
// 15 and 30 m, 200 avatars seen from the open field's first camera spot (1640 boxes) drew 24-36
// frames a second under SwiftShader; at 12 and 20 m (1320 boxes) 1.34 times as many (the median
// of three paired runs).

/** The reaches (metres) from which an avatar is drawn at level 1, then level 2, finest first. */
export const REACHES_M = Object.freeze([[15, 30], [13, 26], [12, 22], [11, 20], [10, 18]].map(Object.freeze));
/** The finest reaches: a crowd whose boxes fit the budget is drawn so. */
export const LEVEL_REACH_M = REACHES_M[0];
/** Boxes of each level's figure. */
export const LEVEL_BOX_COUNTS = Object.freeze([16, 11, 6]);
/** Boxes the avatars in view may cost a frame (at 8 corners a box): what 200 cost at 12 and 20 m. */
export const BOX_BUDGET = 1400;
/** Distances counted for the budget, in 1 m buckets; farther ones fall in the last. */
export const REACH_BUCKETS = 64;

/** Levels of detail (0: the full figure). */
export const LEVELS = LEVEL_REACH_M.length + 1;
/** Radius (metres) of the sphere about the pelvis that holds an avatar in any pose. */
export const AVATAR_RADIUS_M = 1.3;

/** The level of detail (0, 1 or 2) an avatar at distanceM from the camera is drawn with. */
export function crowdLevel(distanceM, reaches = LEVEL_REACH_M) {
  // NaN (an avatar never posed) fails every comparison: level 0.
  let level = 0;
  while (level < reaches.length && distanceM >= reaches[level]) ++level;
  return level;
}

/** The bucket of REACH_BUCKETS that counts an avatar at distanceM (NaN: the first). */
export function reachBucket(distanceM) {
  return distanceM >= 0 ? Math.min(REACH_BUCKETS - 1, Math.floor(distanceM)) : 0;
}

/**
 * The finest reaches of REACHES_M whose boxes fit `budget` for avatars counted by distance in
 * `histogram` (REACH_BUCKETS counts: avatars in view, by reachBucket), else the coarsest.
 */
export function crowdReaches(histogram, budget = BOX_BUDGET) {
  let total = 0;
  for (let b = 0; b < REACH_BUCKETS; ++b) total += histogram[b];
  for (const reaches of REACHES_M) {
    // Avatars within each reach (the reaches are whole metres, so buckets count them exactly).
    let within0 = 0;
    let within1 = 0;
    for (let b = 0; b < reaches[1] && b < REACH_BUCKETS; ++b) {
      if (b < reaches[0]) within0 += histogram[b];
      within1 += histogram[b];
    }
    const boxes = LEVEL_BOX_COUNTS[0] * within0 + LEVEL_BOX_COUNTS[1] * (within1 - within0)
      + LEVEL_BOX_COUNTS[2] * (total - within1);
    if (boxes <= budget) return reaches;
  }
  return REACHES_M[REACHES_M.length - 1];
}

/**
 * The six planes of the view frustum of a projection x view matrix (16 numbers, column-major,
 * as three.js's Matrix4.elements) into out (24 numbers: a, b, c, d per plane, normalised,
 * a x + b y + c z + d >= 0 inside). Allocates nothing.
 */
export function frustumPlanes(m, out) {
  for (let k = 0; k < 6; ++k) {
    const row = k >> 1;            // x, y, z planes
    const sign = k & 1 ? -1 : 1;   // w + row, w - row
    const a = m[3] + sign * m[row];
    const b = m[7] + sign * m[row + 4];
    const c = m[11] + sign * m[row + 8];
    const d = m[15] + sign * m[row + 12];
    const len = Math.sqrt(a * a + b * b + c * c) || 1;
    out[4 * k] = a / len;
    out[4 * k + 1] = b / len;
    out[4 * k + 2] = c / len;
    out[4 * k + 3] = d / len;
  }
  return out;
}

/** Whether the sphere of radius r about (x, y, z) reaches into the frustum of planes (frustumPlanes). */
export function sphereInView(planes, x, y, z, r) {
  for (let k = 0; k < 24; k += 4) {
    if (planes[k] * x + planes[k + 1] * y + planes[k + 2] * z + planes[k + 3] < -r) return false;
  }
  return true;
}
