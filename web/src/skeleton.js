// The standard 16-box figure, mirrored from the simulation's Skeleton::standard() (joint
// offsets and collision boxes in metres, rest pose: upright, facing +Z, the figure's left +X).

/** Number of body parts (and boxes) of an avatar. */
export const PART_COUNT = 16;

/** Height of the pelvis joint above the ground in the rest pose (metres). */
export const STANDING_ROOT_HEIGHT_M = 0.95;

function makeStandard() {
  const parts = new Array(PART_COUNT);
  const set = (i, parent, offset, center, half) => {
    parts[i] = { parent, joint_offset: offset, box_center: center, box_half: half };
  };
  set(0, -1, [0, 0, 0], [0, 0, 0], [0.16, 0.09, 0.1]);
  set(1, 0, [0, 0.1, 0], [0, 0.1, 0], [0.15, 0.1, 0.1]);
  set(2, 1, [0, 0.2, 0], [0, 0.13, 0], [0.18, 0.13, 0.11]);
  set(3, 2, [0, 0.25, 0], [0, 0.125, 0.01], [0.09, 0.125, 0.1]);
  for (let side = 0; side < 2; ++side) {
    const x = side === 0 ? 1 : -1;
    const upper = side === 0 ? 4 : 7;
    set(upper, 2, [x * 0.2, 0.2, 0], [0, -0.15, 0], [0.05, 0.15, 0.05]);
    set(upper + 1, upper, [0, -0.3, 0], [0, -0.13, 0], [0.04, 0.13, 0.04]);
    set(upper + 2, upper + 1, [0, -0.26, 0], [0, -0.08, 0], [0.025, 0.08, 0.04]);
    const thigh = side === 0 ? 10 : 13;
    set(thigh, 0, [x * 0.09, -0.04, 0], [0, -0.22, 0], [0.07, 0.22, 0.07]);
    set(thigh + 1, thigh, [0, -0.44, 0], [0, -0.2, 0], [0.05, 0.2, 0.05]);
    set(thigh + 2, thigh + 1, [0, -0.4, 0], [0, -0.04, 0.05], [0.045, 0.03, 0.12]);
  }
  return Object.freeze(parts.map(Object.freeze));
}

/** The parts of the standard skeleton in index order; parents come before children. */
export const STANDARD_SKELETON = makeStandard();
