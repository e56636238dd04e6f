// Pose evaluation, mirroring the simulation's C++ exactly (server/motion/: SegmentPlayback,
// Clip sampleClip/reversedFrames, PlacedPose placePose/blendPoses/groundOf, ForwardKinematics),
// so that every client poses an avatar as the server does.
//
// A pose is a Float64Array of POSE_STRIDE numbers: the root (pelvis joint) position x, y, z
// (metres), then 16 rotations as quaternions (x, y, z, w), part by part in the protocol's index
// order; rotation 0 is the root orientation, every other one is relative to its parent part.
// Every function writes into arrays the caller owns: nothing allocates per call.

import { PART_COUNT, STANDARD_SKELETON, STANDING_ROOT_HEIGHT_M } from './skeleton.js';

/** Numbers per pose: root xyz + 16 quaternions (x, y, z, w). */
export const POSE_STRIDE = 3 + 4 * PART_COUNT;

const FLOAT_EPSILON = 1.1920929e-7;  // glm::epsilon<float>(), the slerp's lerp threshold
const PI = Math.PI;
const TWO_PI = 2 * Math.PI;

/** A new pose, at the identity (root at the origin, every rotation the identity). */
export function createPose() {
  const pose = new Float64Array(POSE_STRIDE);
  for (let p = 0; p < PART_COUNT; ++p) pose[3 + 4 * p + 3] = 1;
  return pose;
}

/** Wraps an angle (radians) to (-pi, pi], as the C++ wrapAngle. */
export function wrapAngle(radians) {
  let wrapped = (radians + PI) % TWO_PI;  // fmod: keeps the sign of the dividend
  if (wrapped <= 0) wrapped += TWO_PI;
  return wrapped - PI;
}

/** Copies pose `from` into `to`. */
export function copyPose(from, to) {
  for (let i = 0; i < POSE_STRIDE; ++i) to[i] = from[i];
  return to;
}

// glm::slerp followed by glm::normalize, on quaternions stored at offset o of a, b, out.
function slerpInto(a, b, o, t, flip, out) {
  const ax = a[o], ay = a[o + 1], az = a[o + 2], aw = a[o + 3];
  let bx = b[o] * flip, by = b[o + 1] * flip, bz = b[o + 2] * flip, bw = b[o + 3] * flip;
  let cosTheta = ax * bx + ay * by + az * bz + aw * bw;
  if (cosTheta < 0) {
    bx = -bx; by = -by; bz = -bz; bw = -bw;
    cosTheta = -cosTheta;
  }
  let x, y, z, w;
  if (cosTheta > 1 - FLOAT_EPSILON) {
    x = ax + (bx - ax) * t; y = ay + (by - ay) * t; z = az + (bz - az) * t; w = aw + (bw - aw) * t;
  } else {
    const angle = Math.acos(cosTheta);
    const s = Math.sin(angle);
    const wa = Math.sin((1 - t) * angle) / s;
    const wb = Math.sin(t * angle) / s;
    x = wa * ax + wb * bx; y = wa * ay + wb * by; z = wa * az + wb * bz; w = wa * aw + wb * bw;
  }
  const length = Math.sqrt(x * x + y * y + z * z + w * w);
  if (length <= 0) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
  } else {
    out[o] = x / length; out[o + 1] = y / length; out[o + 2] = z / length; out[o + 3] = w / length;
  }
}

/** blendPoses: a pose between a and b at weight t of b, roots lerped, rotations slerped. */
export function blendPoses(a, b, t, out) {
  const x = a[0] + (b[0] - a[0]) * t;
  const y = a[1] + (b[1] - a[1]) * t;
  const z = a[2] + (b[2] - a[2]) * t;
  for (let p = 0; p < PART_COUNT; ++p) {
    const o = 3 + 4 * p;
    const dot = a[o] * b[o] + a[o + 1] * b[o + 1] + a[o + 2] * b[o + 2] + a[o + 3] * b[o + 3];
    slerpInto(a, b, o, t, dot < 0 ? -1 : 1, out);  // the short way round
  }
  out[0] = x; out[1] = y; out[2] = z;
  return out;
}

// Hamilton product l * r of quaternions (x, y, z, w) into out at offset oo.
function multiplyInto(lx, ly, lz, lw, rx, ry, rz, rw, out, oo) {
  out[oo] = lw * rx + lx * rw + ly * rz - lz * ry;
  out[oo + 1] = lw * ry - lx * rz + ly * rw + lz * rx;
  out[oo + 2] = lw * rz + lx * ry - ly * rx + lz * rw;
  out[oo + 3] = lw * rw - lx * rx - ly * ry - lz * rz;
}

/** placePose: a pose given in the frame of ground placement (x, z, yaw) mapped to the world. */
export function placePose(x, z, yaw, local, out) {
  if (out !== local) copyPose(local, out);
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  const lx = local[0], lz = local[2];
  out[0] = c * lx + s * lz + x;
  out[1] = local[1];
  out[2] = -s * lx + c * lz + z;
  const h = yaw / 2;
  multiplyInto(0, Math.sin(h), 0, Math.cos(h), local[3], local[4], local[5], local[6], out, 3);
  return out;
}

/** unplacePose: a world pose expressed in the frame of placement (x, z, yaw). */
export function unplacePose(x, z, yaw, world, out) {
  if (out !== world) copyPose(world, out);
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  const dx = world[0] - x;
  const dz = world[2] - z;
  out[0] = c * dx - s * dz;
  out[1] = world[1];
  out[2] = s * dx + c * dz;
  const h = -yaw / 2;
  multiplyInto(0, Math.sin(h), 0, Math.cos(h), world[3], world[4], world[5], world[6], out, 3);
  return out;
}

/**
 * groundOf: where a pose stands on the ground, as out = [x, z, yaw]: the root projected to the
 * ground, and the heading read off the pelvis' left axis.
 */
export function groundOf(pose, out) {
  const qx = pose[3], qy = pose[4], qz = pose[5], qw = pose[6];
  // The pelvis' left axis: the rotation applied to (1, 0, 0).
  const leftX = 1 - 2 * (qy * qy + qz * qz);
  const leftZ = 2 * (qx * qz - qw * qy);
  out[0] = pose[0];
  out[1] = pose[2];
  out[2] = wrapAngle(Math.atan2(-leftZ, leftX));
  return out;
}

/** rebasedFrames: the same frames re-based so that frame 0 stands at the identity placement. */
export function rebasedFrames(frames) {
  if (frames.length === 0) return [];
  const base = groundOf(frames[0], [0, 0, 0]);
  return frames.map((f) => unplacePose(base[0], base[1], base[2], f, createPose()));
}

/** reversedFrames: the frames played backwards, re-based to start at the identity placement. */
export function reversedFrames(frames) {
  return rebasedFrames(frames.slice().reverse());
}

/** The error of a library file the client cannot use. */
export class MotionLibraryError extends Error {}

const fail = (what) => {
  throw new MotionLibraryError(what);
};

/**
 * The motion library (the document served at the welcome's library URL): the clips, their
 * frames (inverse clips derived from their source, backwards) and their successor placements.
 */
export class MotionLibrary {
  /** Builds the library from a parsed library document; throws MotionLibraryError. */
  constructor(doc, origin = 'motion library') {
    const where = (clip, field) => `${origin}: clip ${clip.id} (${clip.name}), field '${field}'`;
    if (typeof doc !== 'object' || doc === null || doc.format !== 'feint-motion-library') {
      fail(`${origin}: field 'format': not a feint-motion-library document`);
    }
    if (!(doc.fps > 0) || !Number.isFinite(doc.fps)) fail(`${origin}: field 'fps': must be positive`);
    if (!Number.isInteger(doc.blend_frames) || doc.blend_frames < 1) {
      fail(`${origin}: field 'blend_frames': must be an integer of 1 or more`);
    }
    if (!Array.isArray(doc.clips) || doc.clips.length === 0) fail(`${origin}: field 'clips': no clip`);
    /** Frames per second of every clip. */
    this.fps = doc.fps;
    /** Frames of overlap (blend) between consecutive clips. */
    this.blendFrames = doc.blend_frames;
    const raw = doc.clips.map((c, i) => {
      if (typeof c !== 'object' || c === null || c.id !== i + 1) {
        fail(`${origin}: clips[${i}], field 'id': expected ${i + 1} (ids run 1..N in order)`);
      }
      const goesOn = c.goes_on ?? 0;
      if (goesOn !== 0 && !(Array.isArray(c.next) && c.next.includes(goesOn))) {
        fail(`${origin}: clip ${c.id} (${c.name}), field 'goes_on': must be one of 'next'`);
      }
      const clip = {
        id: c.id, name: String(c.name), next: c.next, goesOn, inverse_of: c.inverse_of ?? 0, frames: [],
        knockout: c.knockout === true,
      };
      if (clip.inverse_of === 0) {
        if (!Array.isArray(c.poses)) fail(`${where(clip, 'poses')}: missing`);
        c.poses.forEach((a, f) => {
          if (!Array.isArray(a) || a.length !== POSE_STRIDE || !a.every(Number.isFinite)) {
            fail(`${where(clip, `poses[${f}]`)}: expected ${POSE_STRIDE} finite numbers`);
          }
          const pose = createPose();
          pose[0] = a[0]; pose[1] = a[1]; pose[2] = a[2];
          for (let p = 0; p < PART_COUNT; ++p) {
            const o = 3 + 4 * p;  // file order w, x, y, z
            pose[o] = a[o + 1]; pose[o + 1] = a[o + 2]; pose[o + 2] = a[o + 3]; pose[o + 3] = a[o];
          }
          clip.frames.push(pose);
        });
      }
      return clip;
    });
    for (const clip of raw) {
      if (clip.inverse_of === 0) continue;
      const source = raw[clip.inverse_of - 1];
      if (!source || source.inverse_of !== 0) fail(`${where(clip, 'inverse_of')}: not a source clip`);
      clip.frames = reversedFrames(source.frames);
    }
    /** Clips by id. */
    this.clips = new Map();
    for (const clip of raw) {
      if (clip.frames.length <= this.blendFrames || clip.frames.length < 2) {
        fail(`${where(clip, 'frames')}: needs more frames than the blend overlap`);
      }
      const ground = [0, 0, 0];
      groundOf(clip.frames[clip.frames.length - this.blendFrames], ground);
      this.clips.set(clip.id, {
        id: clip.id,
        name: clip.name,
        next: clip.next,
        goesOn: clip.goesOn,  // the successor that goes on with the same motion (0: none)
        knockout: clip.knockout,  // played only when the avatar is knocked out (never planned)
        frames: clip.frames,
        frameCount: clip.frames.length,
        successor: ground,  // where the next clip's frame 0 stands, in this clip's frame
      });
    }
  }

  /** Seconds from a clip's frame 0 to its successor's frame 0 (the blend window opens). */
  advanceSeconds(clipId) {
    const clip = this.clips.get(clipId);
    return clip ? (clip.frameCount - this.blendFrames) / this.fps : 0;
  }
}

/** sampleClip: the clip's pose at a fractional frame (clamped), neighbours interpolated. */
export function sampleClip(clip, frame, out) {
  const last = clip.frameCount - 1;
  const f = Math.min(Math.max(frame, 0), last);
  const i = Math.min(Math.floor(f), last);
  const t = Math.fround(f - i);
  if (i >= last || t <= 0) return copyPose(clip.frames[i], out);
  return blendPoses(clip.frames[i], clip.frames[i + 1], t, out);
}

const scratchCurrent = createPose();
const scratchPrevious = createPose();
const restPose = createPose();
restPose[1] = STANDING_ROOT_HEIGHT_M;

function placedSample(library, segment, timeS, out) {
  const clip = library.clips.get(segment.clip);
  if (!clip) return placePose(segment.x_m, segment.z_m, segment.yaw_rad, restPose, out);
  sampleClip(clip, (timeS - segment.start_time_s) * library.fps, out);
  return placePose(segment.x_m, segment.z_m, segment.yaw_rad, out, out);  // in place
}

/**
 * segmentPose: the world pose at `timeS` (seconds) of an avatar playing segment `current`
 * ({clip, start_time_s, x_m, z_m, yaw_rad, blend_frames?}) after `previous` (or null), blended
 * over the first blend frames of `current` (a blend lifted onto the ground where it would reach
 * below it), exactly as server/motion/SegmentPlayback.h states.
 */
export function segmentPose(library, current, previous, timeS, out) {
  const f = (timeS - current.start_time_s) * library.fps;
  if (previous && f < 0) return placedSample(library, previous, timeS, out);
  const n = current.blend_frames ?? library.blendFrames;
  // A clip going on (the previous clip's goes_on) plays the same frames: nothing to blend.
  const goesOn = previous && library.clips.get(previous.clip)?.goesOn === current.clip;
  if (!previous || f >= n || goesOn) return placedSample(library, current, timeS, out);
  placedSample(library, current, timeS, scratchCurrent);
  placedSample(library, previous, timeS, scratchPrevious);
  // Legs swung between two poses can reach below the ground that both stood on: lifted back
  // to it (or to the lower of the two, where one already reached below it).
  const floor = Math.min(0, lowestPoint(scratchPrevious), lowestPoint(scratchCurrent));
  blendPoses(scratchPrevious, scratchCurrent, Math.fround(f / n), out);
  const lowest = lowestPoint(out);
  if (lowest < floor) out[1] += floor - lowest;
  return out;
}

const scratchPositions = new Float64Array(3 * PART_COUNT);
const scratchRotations = new Float64Array(4 * PART_COUNT);

/**
 * lowestPoint: the world y of the lowest corner of a pose's 16 part boxes (each oriented box's
 * axis-aligned bound), as the C++ lowestPoint (server/motion/SegmentPlayback.h).
 */
export function lowestPoint(pose, skeleton = STANDARD_SKELETON) {
  forwardKinematics(pose, scratchPositions, scratchRotations, skeleton);
  let lowest = Infinity;
  for (let i = 0; i < PART_COUNT; ++i) {
    const part = skeleton[i];
    const o = 4 * i;
    const x = scratchRotations[o], y = scratchRotations[o + 1];
    const z = scratchRotations[o + 2], w = scratchRotations[o + 3];
    // The rotation matrix's world-y row.
    const r0 = 2 * (x * y + w * z);
    const r1 = 1 - 2 * (x * x + z * z);
    const r2 = 2 * (y * z - w * x);
    const c = part.box_center;
    const h = part.box_half;
    const centerY = scratchPositions[3 * i + 1] + r0 * c[0] + r1 * c[1] + r2 * c[2];
    const halfY = Math.abs(r0) * h[0] + Math.abs(r1) * h[1] + Math.abs(r2) * h[2];
    lowest = Math.min(lowest, centerY - halfY);
  }
  return lowest;
}

/**
 * forwardKinematics: every part's world joint position (positions: 16 x 3) and orientation
 * (rotations: 16 x 4, quaternions x, y, z, w) for a world pose, over the standard skeleton.
 */
export function forwardKinematics(pose, positions, rotations, skeleton = STANDARD_SKELETON) {
  positions[0] = pose[0]; positions[1] = pose[1]; positions[2] = pose[2];
  rotations[0] = pose[3]; rotations[1] = pose[4]; rotations[2] = pose[5]; rotations[3] = pose[6];
  for (let i = 1; i < PART_COUNT; ++i) {
    const part = skeleton[i];
    const po = 3 * part.parent;
    const ro = 4 * part.parent;
    const qx = rotations[ro], qy = rotations[ro + 1], qz = rotations[ro + 2], qw = rotations[ro + 3];
    const v = part.joint_offset;
    // v rotated by q: v + 2w (u x v) + 2 u x (u x v), u = (qx, qy, qz)
    const tx = 2 * (qy * v[2] - qz * v[1]);
    const ty = 2 * (qz * v[0] - qx * v[2]);
    const tz = 2 * (qx * v[1] - qy * v[0]);
    positions[3 * i] = positions[po] + v[0] + qw * tx + (qy * tz - qz * ty);
    positions[3 * i + 1] = positions[po + 1] + v[1] + qw * ty + (qz * tx - qx * tz);
    positions[3 * i + 2] = positions[po + 2] + v[2] + qw * tz + (qx * ty - qy * tx);
    const o = 3 + 4 * i;
    multiplyInto(qx, qy, qz, qw, pose[o], pose[o + 1], pose[o + 2], pose[o + 3], rotations, 4 * i);
  }
}

/** composePlacement: placement (x, z, yaw) followed by `relative` ([x, z, yaw]) into out. */
export function composePlacement(x, z, yaw, relative, out) {
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  const rx = relative[0], rz = relative[1];
  out[0] = c * rx + s * rz + x;
  out[1] = -s * rx + c * rz + z;
  out[2] = wrapAngle(yaw + relative[2]);
  return out;
}

/** Segments an avatar keeps (the current one, the one before it, and those to come). */
const TRACK_CAPACITY = 8;

/**
 * How far apart (seconds) two start times may be and still be the same: wire times are whole
 * milliseconds, implicit ones are not.
 */
export const SAME_START_S = 0.002;

const scratchPlacement = [0, 0, 0];
const scratchFollowing = { clip: 0, start_time_s: 0, x_m: 0, z_m: 0, yaw_rad: 0, blend_frames: undefined };

/** When the segment after `segment` starts (seconds): when its blend window opens. */
function successorStart(library, segment) {
  return segment.start_time_s + library.advanceSeconds(segment.clip);
}

/**
 * followingSegment (server/motion/SegmentPlayback.h): the segment of clip `next` that follows
 * `segment`, as every segment the server appends does: it starts when `segment`'s blend window
 * opens, where and facing the way `segment` then stands (its clip's successor placement), with
 * the library's blend. Written into out; `segment`'s clip is in the library.
 */
function followingSegment(library, segment, next, out) {
  composePlacement(segment.x_m, segment.z_m, segment.yaw_rad, library.clips.get(segment.clip).successor,
    scratchPlacement);
  out.clip = next;
  out.start_time_s = successorStart(library, segment);
  out.x_m = scratchPlacement[0];
  out.z_m = scratchPlacement[1];
  out.yaw_rad = scratchPlacement[2];
  out.blend_frames = undefined;
  return out;
}

/**
 * The segment stream of one avatar, ordered by start time, evaluated at any time. Holds a
 * fixed number of segment records (no allocation after construction).
 *
 * The stream leaves out predictable segments (protocol 2): when time reaches the start of a
 * segment's successor and none was sent for it, a clip with `goes_on` is followed by that clip
 * at the segment's start plus its advance, where its successors stand (extend, called by poseAt).
 * A segment that arrives replaces every one at or after its start, implicit ones included; so
 * does a continuation (protocol 3), placed after the held segment it follows (applyContinuation).
 */
export class SegmentTrack {
  constructor() {
    this.m_segments = [];
    for (let i = 0; i < TRACK_CAPACITY; ++i) {
      this.m_segments.push({ clip: 0, start_time_s: 0, x_m: 0, z_m: 0, yaw_rad: 0, blend_frames: undefined });
    }
    this.m_count = 0;
  }

  /** Number of segments held. */
  get size() {
    return this.m_count;
  }

  /** Forgets every segment. */
  clear() {
    this.m_count = 0;
  }

  /**
   * Adds a segment (a decoded segment tuple with start_time_s). Segments arrive in start order;
   * one that starts no later than held ones replaces them (a re-plan, or implicit segments of
   * a clip that did not go on).
   */
  add(clip, startTimeS, xM, zM, yawRad, blendFrames) {
    while (this.m_count > 0 && this.m_segments[this.m_count - 1].start_time_s >= startTimeS - SAME_START_S) {
      --this.m_count;
    }
    this.insertAt(this.m_count, clip, startTimeS, xM, zM, yawRad, blendFrames);
  }

  // Puts a segment at index `at` (records after it move up); a full track recycles its oldest.
  insertAt(at, clip, startTimeS, xM, zM, yawRad, blendFrames) {
    if (this.m_count === TRACK_CAPACITY) {
      if (at === 0) return;  // older than everything kept: of no use
      const oldest = this.m_segments.shift();  // recycle the oldest record
      this.m_segments.splice(at - 1, 0, oldest);
      this.set(oldest, clip, startTimeS, xM, zM, yawRad, blendFrames);
      return;
    }
    const record = this.m_segments[this.m_count];
    this.m_segments.splice(this.m_count, 1);
    this.m_segments.splice(at, 0, record);
    this.set(record, clip, startTimeS, xM, zM, yawRad, blendFrames);
    ++this.m_count;
  }

  /**
   * Adds the implicit segments that start by timeS: after every held segment whose clip goes
   * on and whose successor was not sent (also between two sent ones).
   */
  extend(library, timeS) {
    for (let k = 0; k < this.m_count; ++k) {
      const a = this.m_segments[k];
      const clip = library.clips.get(a.clip);
      if (!clip) continue;
      const next = successorStart(library, a);
      if (next > timeS + 1e-9) break;  // later segments' successors start later still
      if (!clip.goesOn || !library.clips.has(clip.goesOn)) continue;
      if (k + 1 < this.m_count && this.m_segments[k + 1].start_time_s <= next + SAME_START_S) continue;
      const full = this.m_count === TRACK_CAPACITY;
      if (full && k === 0) return;  // nothing older to give up
      const s = followingSegment(library, a, clip.goesOn, scratchFollowing);
      this.insertAt(k + 1, s.clip, s.start_time_s, s.x_m, s.z_m, s.yaw_rad, s.blend_frames);
      if (full) --k;  // the oldest record was recycled: everything moved down one
    }
  }

  /**
   * Applies a continuation (protocol 3): clip `clip` goes on from where a held segment ends at
   * endS (seconds). With the implicit segments up to endS added, the last held segment whose
   * successor starts within SAME_START_S of endS is followed by `clip` (followingSegment: at
   * that start, at its successor placement, with the library's blend), added by the rule of add.
   * Returns false, the track left as it was, when no held segment ends there (the stream was
   * lost).
   */
  applyContinuation(library, clip, endS) {
    savedTrack.copyFrom(this);
    this.extend(library, endS);
    for (let k = this.m_count - 1; k >= 0; --k) {
      const a = this.m_segments[k];
      if (!library.clips.has(a.clip) || Math.abs(successorStart(library, a) - endS) > SAME_START_S) continue;
      const s = followingSegment(library, a, clip, scratchFollowing);
      this.add(s.clip, s.start_time_s, s.x_m, s.z_m, s.yaw_rad, s.blend_frames);
      return true;
    }
    this.copyFrom(savedTrack);
    return false;
  }

  /** Makes this track hold copies of the segments `other` holds. */
  copyFrom(other) {
    for (let i = 0; i < other.m_count; ++i) {
      const r = other.m_segments[i];
      this.set(this.m_segments[i], r.clip, r.start_time_s, r.x_m, r.z_m, r.yaw_rad, r.blend_frames);
    }
    this.m_count = other.m_count;
  }

  set(record, clip, startTimeS, xM, zM, yawRad, blendFrames) {
    record.clip = clip;
    record.start_time_s = startTimeS;
    record.x_m = xM;
    record.z_m = zM;
    record.yaw_rad = yawRad;
    record.blend_frames = blendFrames;
  }

  /** Index of the segment playing at timeS: the last that started by then (0 if none has). */
  currentIndex(timeS) {
    let i = this.m_count - 1;
    while (i > 0 && this.m_segments[i].start_time_s > timeS) --i;
    return i;
  }

  /** Drops segments that can no longer matter at times after timeS. */
  prune(timeS) {
    const keepFrom = this.currentIndex(timeS) - 1;
    for (let k = 0; k < keepFrom; ++k) {
      const old = this.m_segments.shift();
      this.m_segments.splice(this.m_count - 1, 0, old);
      --this.m_count;
    }
  }

  /** The segment playing at timeS, or null when the track is empty. */
  current(timeS) {
    return this.m_count === 0 ? null : this.m_segments[this.currentIndex(timeS)];
  }

  /** The segment at index i (0: the oldest held), or null. */
  segment(i) {
    return i >= 0 && i < this.m_count ? this.m_segments[i] : null;
  }

  /**
   * The world pose at timeS into out, implicit segments added up to then; false (out
   * untouched) when the track is empty.
   */
  poseAt(library, timeS, out) {
    if (this.m_count === 0) return false;
    this.extend(library, timeS);
    const i = this.currentIndex(timeS);
    segmentPose(library, this.m_segments[i], i > 0 ? this.m_segments[i - 1] : null, timeS, out);
    return true;
  }
}

// What a track held before a continuation, to put back when it is refused.
const savedTrack = new SegmentTrack();
