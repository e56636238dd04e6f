// The crowd's pose as structure-of-arrays typed arrays, one slot per avatar: what the crowd
// mesh's vertex shader reads (every part's world joint position and rotation, the shirt colour,
// the health), laid out as RGBA float texels, plus the pelvis and
// head positions and the frame each slot was last posed in. Slots are dense: removing one
// moves the last into its place. Writing allocates nothing; only growing does, in chunks.

import { PART_COUNT } from './skeleton.js';

/**
 * Texels (4 floats each) per avatar: 2 per part (joint position x, y, z and w = 1 once posed:
 * the slot is drawn; rotation quaternion x, y, z, w), then the shirt.
 */
export const TEXELS_PER_AVATAR = 2 * PART_COUNT + 1;
/** Texel of an avatar's shirt colour (linear r, g, b) and health fraction (a). */
export const SHIRT_TEXEL = 2 * PART_COUNT;
/**
 * Avatars in a row of the pose texture: a power of 2, so that a shader finds an avatar's texels
 * with a mask and a shift (integer division is slow in a software renderer's vertex shader).
 */
export const AVATARS_PER_ROW = 32;
/** Width of the pose texture in texels. */
export const TEXTURE_WIDTH = AVATARS_PER_ROW * TEXELS_PER_AVATAR;
/** Slots are added this many at a time (a multiple of AVATARS_PER_ROW). */
export const CAPACITY_CHUNK = 256;

const FLOATS = 4 * TEXELS_PER_AVATAR;

/** The pose data of a crowd. */
export class PoseBuffer {
  constructor() {
    /** Slots allocated. */
    this.capacity = 0;
    /** Slots in use (0 .. count-1). */
    this.count = 0;
    /** Texel data: TEXELS_PER_AVATAR RGBA texels per slot, AVATARS_PER_ROW slots per row. */
    this.texels = new Float32Array(0);
    /** Rows of the texel data. */
    this.rows = 0;
    /** Pelvis (part 0 joint) world position per slot: x, y, z. */
    this.pelvis = new Float32Array(0);
    /** Frame number each slot was last posed in (-1: never). */
    this.posedFrame = new Int32Array(0);
    /** Avatar id per slot. */
    this.ids = new Int32Array(0);
    /** Slot per avatar id. */
    this.slotOf = new Map();
  }

  /** Grows the arrays (in chunks of CAPACITY_CHUNK) to hold n slots; true when they grew. */
  reserve(n) {
    if (n <= this.capacity) return false;
    const capacity = Math.ceil(n / CAPACITY_CHUNK) * CAPACITY_CHUNK;
    const rows = capacity / AVATARS_PER_ROW;
    const texels = new Float32Array(rows * TEXTURE_WIDTH * 4);
    texels.set(this.texels.subarray(0, Math.min(this.texels.length, texels.length)));
    const pelvis = new Float32Array(3 * capacity);
    pelvis.set(this.pelvis);
    const posedFrame = new Int32Array(capacity).fill(-1);
    posedFrame.set(this.posedFrame);
    const ids = new Int32Array(capacity);
    ids.set(this.ids);
    Object.assign(this, { capacity, rows, texels, pelvis, posedFrame, ids });
    return true;
  }

  /** The slot of avatar id, added (not drawn, never posed) if it has none. */
  add(id) {
    let slot = this.slotOf.get(id);
    if (slot !== undefined) return slot;
    this.reserve(this.count + 1);
    slot = this.count++;
    this.slotOf.set(id, slot);
    this.ids[slot] = id;
    this.posedFrame[slot] = -1;
    this.texels.fill(0, slot * FLOATS, (slot + 1) * FLOATS);
    return slot;
  }

  /** Avatar id starts over (spawned again): not drawn until posed, and posed at once. */
  restart(id) {
    const slot = this.slotOf.get(id);
    if (slot === undefined) return;
    this.posedFrame[slot] = -1;
    this.texels.fill(0, slot * FLOATS, (slot + 1) * FLOATS);
  }

  /** Removes avatar id's slot; the last slot moves into it. */
  remove(id) {
    const slot = this.slotOf.get(id);
    if (slot === undefined) return;
    this.slotOf.delete(id);
    const last = --this.count;
    if (slot !== last) {
      this.texels.copyWithin(slot * FLOATS, last * FLOATS, (last + 1) * FLOATS);
      this.pelvis.copyWithin(3 * slot, 3 * last, 3 * last + 3);
      this.posedFrame[slot] = this.posedFrame[last];
      this.ids[slot] = this.ids[last];
      this.slotOf.set(this.ids[slot], slot);
    }
  }

  /**
   * Writes a slot's pose from forward kinematics: positions (16 x 3) and rotations (16 x 4,
   * quaternions x, y, z, w) of every part's joint; marks it drawn and posed in `frame`.
   */
  writePose(slot, positions, rotations, frame) {
    const t = this.texels;
    let o = slot * FLOATS;
    for (let p = 0; p < PART_COUNT; ++p, o += 8) {
      t[o] = positions[3 * p]; t[o + 1] = positions[3 * p + 1]; t[o + 2] = positions[3 * p + 2]; t[o + 3] = 1;
      t[o + 4] = rotations[4 * p]; t[o + 5] = rotations[4 * p + 1];
      t[o + 6] = rotations[4 * p + 2]; t[o + 7] = rotations[4 * p + 3];
    }
    this.pelvis[3 * slot] = positions[0];
    this.pelvis[3 * slot + 1] = positions[1];
    this.pelvis[3 * slot + 2] = positions[2];
    this.posedFrame[slot] = frame;
  }

  /** Writes a slot's shirt colour (linear r, g, b) and health fraction (clamped to [0, 1]). */
  writeLook(slot, r, g, b, health) {
    const o = slot * FLOATS + 4 * SHIRT_TEXEL;
    this.texels[o] = r;
    this.texels[o + 1] = g;
    this.texels[o + 2] = b;
    this.texels[o + 3] = Math.max(0, Math.min(1, health));
  }

  /** Whether a slot is drawn (it has been posed). */
  drawn(slot) {
    return this.texels[slot * FLOATS + 3] === 1;
  }

  /** Part p's joint position of a slot into out [x, y, z]. */
  joint(slot, p, out) {
    const o = slot * FLOATS + 8 * p;
    out[0] = this.texels[o];
    out[1] = this.texels[o + 1];
    out[2] = this.texels[o + 2];
    return out;
  }
}
