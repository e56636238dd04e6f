// Binary sampled-pose frames (protocol/README.md, "Sampled poses"): encode and decode, with the
// same layout, quantization and validation as the C++ codec (protocol/cpp/src/PoseCodec.cpp).

import { BinaryFrameKind, headerRefusal, pushHeader } from './frameHeader.js';
import { PART_NAMES } from './messages.js';

export const POSE_HEADER_BYTES = 34;
export const POSE_AVATAR_BYTES = 72;
const VERSION = 1;
const HEADER_RULES = {
  kind: BinaryFrameKind.POSE,
  format: VERSION,
  minBytes: POSE_HEADER_BYTES,
  tooShort: 'shorter than the pose header',
  otherKind: 'not a pose snapshot',
  otherFormat: 'pose frame of another protocol version',
};
const SQRT2 = 1.4142135623730951;
const COMPONENT_MAX = 1022;
const ROOT_LEVELS = 65535;
const PART_COUNT = PART_NAMES.length;

const roundAway = (x) => (x < 0 ? -Math.round(-x) : Math.round(x));
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
const f32 = Math.fround;

/** Packs a quaternion [x, y, z, w] as smallest-three (2-bit index + 3 x 10 bits). */
export function packRotation(q) {
  let c = q.map(Number);
  const length = Math.sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  if (!Number.isFinite(length) || length < 1e-12) c = [0, 0, 0, 1];
  else c = c.map((v) => v / length);
  let largest = 0;
  for (let i = 1; i < 4; ++i) if (Math.abs(c[i]) > Math.abs(c[largest])) largest = i;
  const sign = c[largest] < 0 ? -1 : 1;
  let bits = largest * 2 ** 30;
  let shift = 20;
  for (let i = 0; i < 4; ++i) {
    if (i === largest) continue;
    const u = clamp(roundAway((sign * c[i] * SQRT2 + 1) * 511), 0, COMPONENT_MAX);
    bits += u * 2 ** shift;
    shift -= 10;
  }
  return bits;
}

/** Unpacks a packed rotation to [x, y, z, w], or null if the bits are not a rotation. */
export function unpackRotation(bits) {
  const largest = Math.floor(bits / 2 ** 30);
  const q = [0, 0, 0, 0];
  let sum = 0;
  let shift = 20;
  for (let i = 0; i < 4; ++i) {
    if (i === largest) continue;
    const u = Math.floor(bits / 2 ** shift) & 0x3ff;
    shift -= 10;
    if (u > COMPONENT_MAX) return null;
    q[i] = (u / 511 - 1) / SQRT2;
    sum += q[i] * q[i];
  }
  if (sum > 1) return null;
  q[largest] = Math.sqrt(1 - sum);
  return q.map(f32);
}

const error = (code, message, field) => ({ ok: false, error: { code, message, field } });

/**
 * Decodes a pose frame (ArrayBuffer, typed array or DataView) into its meaning:
 * {ok: true, snapshot: {time_ms, bounds_min_m, bounds_max_m, avatars: [{avatar, root_m,
 * rotations}]}} or {ok: false, error}.
 */
export function decodePoseSnapshot(data, maxFrameBytes = 1 << 20) {
  const bytes = data instanceof ArrayBuffer ? new Uint8Array(data)
    : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const refused = headerRefusal(bytes, maxFrameBytes, HEADER_RULES);
  if (refused) return { ok: false, error: refused };
  const snapshot = { time_ms: view.getUint32(4, true), bounds_min_m: [], bounds_max_m: [], avatars: [] };
  for (let axis = 0; axis < 3; ++axis) {
    const lo = view.getFloat32(8 + 4 * axis, true);
    const hi = view.getFloat32(20 + 4 * axis, true);
    if (!Number.isFinite(lo) || !Number.isFinite(hi) || !(lo < hi)) {
      return error('bad_value', 'bounds must be finite with min < max', `/bounds_max_m/${axis}`);
    }
    snapshot.bounds_min_m.push(lo);
    snapshot.bounds_max_m.push(hi);
  }
  const count = view.getUint16(32, true);
  if (bytes.length !== POSE_HEADER_BYTES + count * POSE_AVATAR_BYTES) {
    return error('bad_binary', `length does not match ${count} avatars`, '/avatars');
  }
  for (let i = 0; i < count; ++i) {
    const at = POSE_HEADER_BYTES + i * POSE_AVATAR_BYTES;
    const root = [0, 1, 2].map((axis) => {
      const lo = snapshot.bounds_min_m[axis];
      const hi = snapshot.bounds_max_m[axis];
      return f32(lo + view.getUint16(at + 2 + 2 * axis, true) * ((hi - lo) / ROOT_LEVELS));
    });
    const rotations = [];
    for (let part = 0; part < PART_COUNT; ++part) {
      const q = unpackRotation(view.getUint32(at + 8 + 4 * part, true));
      if (!q) return error('out_of_range', 'not a unit quaternion', `/avatars/${i}/rotations/${part}`);
      rotations.push(q);
    }
    snapshot.avatars.push({ avatar: view.getUint16(at, true), root_m: root, rotations });
  }
  return { ok: true, snapshot };
}

/** Encodes a snapshot meaning (see decodePoseSnapshot) as a pose frame (Uint8Array). */
export function encodePoseSnapshot(snapshot) {
  const count = Math.min(snapshot.avatars.length, 65535);
  const bytes = new Uint8Array(POSE_HEADER_BYTES + count * POSE_AVATAR_BYTES);
  const view = new DataView(bytes.buffer);
  const header = [];
  pushHeader(header, BinaryFrameKind.POSE, VERSION, 0, snapshot.time_ms);
  bytes.set(header);
  const lo = snapshot.bounds_min_m.map(f32);
  const hi = snapshot.bounds_max_m.map(f32);
  for (let axis = 0; axis < 3; ++axis) {
    view.setFloat32(8 + 4 * axis, lo[axis], true);
    view.setFloat32(20 + 4 * axis, hi[axis], true);
  }
  view.setUint16(32, count, true);
  for (let i = 0; i < count; ++i) {
    const pose = snapshot.avatars[i];
    const at = POSE_HEADER_BYTES + i * POSE_AVATAR_BYTES;
    view.setUint16(at, pose.avatar, true);
    for (let axis = 0; axis < 3; ++axis) {
      const t = (f32(pose.root_m[axis]) - lo[axis]) / (hi[axis] - lo[axis]);
      const q = clamp(roundAway((Number.isNaN(t) ? 0 : t) * ROOT_LEVELS), 0, ROOT_LEVELS);
      view.setUint16(at + 2 + 2 * axis, q, true);
    }
    for (let part = 0; part < PART_COUNT; ++part) {
      view.setUint32(at + 8 + 4 * part, packRotation(pose.rotations[part].map(f32)), true);
    }
  }
  return bytes;
}
