// Predicted pose frames, frame format 2 (protocol/README.md, "Predicted poses (version 7)"):
// each frame coded against the session's frame before it. Quantization, the history both ends
// hold, the predictions, the encoder's choice and the decoder's checks (in the same order, with
// the same codes and fields) are those of the C++ codec (protocol/cpp/src/PoseStreamCodec.cpp),
// so that both write the same bytes and refuse the same frames.

import { Failure, fail } from './failure.js';
import { BinaryFrameKind, headerRefusal, pushHeader } from './frameHeader.js';
import { PART_NAMES } from './messages.js';
import { asBytes, readVarint, unzigzag, writeVarint, zigzag } from './varint.js';

/** The format version of predicted pose frames (byte 2). */
export const POSE_STREAM_FRAME_VERSION = 2;
/** Bytes of the fixed header (magic, kind, format, flags, time). */
export const POSE_STREAM_HEADER_BYTES = 8;
/** A rotation component's unit: 1/1023. */
export const ROTATION_UNITS = 1023;
/** The largest root coordinate, in millimetres (24 bits, two's complement). */
export const ROOT_LIMIT_MM = 2 ** 23 - 1;
/** The most avatars a frame holds. */
export const MAX_POSE_STREAM_AVATARS = 65536;
/** Above this many milliseconds between frames, extrapolation is holding. */
export const MAX_EXTRAPOLATION_MS = 60000;
/** The predictions by their number on the wire. */
export const PREDICTION_NAMES = Object.freeze(['none', 'hold', 'extrapolate']);

const FLAG_KEY = 0x01;
const HEADER_RULES = {
  kind: BinaryFrameKind.POSE,
  format: POSE_STREAM_FRAME_VERSION,
  flags: FLAG_KEY,
  minBytes: POSE_STREAM_HEADER_BYTES + 2, // a seq and a count at least
  tooShort: 'shorter than the pose header',
  otherKind: 'not a pose snapshot',
  otherFormat: 'pose frame of another format',
  otherFlags: 'flags other than key must be 0',
};
const PART_COUNT = PART_NAMES.length;
const MAX_AVATAR = 65535;
const NONE = 0;
const HOLD = 1;
const EXTRAPOLATE = 2;
const ROOT_BITS = 24;
const COMPONENT_BITS = 11;
/** A pose's integers: 3 roots, then 16 rotations of x, y, z, w. */
const VALUE_COUNT = 3 + 4 * PART_COUNT;
/** A whole record's values' bits (the id's step and the prediction aside). */
const WHOLE_BITS = 3 * ROOT_BITS + 4 * PART_COUNT * COMPONENT_BITS;
// A rotation rounded component by component has a length of 1023 ± 1: a little slack.
const MIN_LENGTH2 = 1021 * 1021;
const MAX_LENGTH2 = 1025 * 1025;

const limitOf = (k) => (k < 3 ? ROOT_LIMIT_MM : ROTATION_UNITS);
const widthOf = (k) => (k < 3 ? ROOT_BITS : COMPONENT_BITS);
// Rounded half away from zero, as std::round (and never -0).
const roundAway = (x) => (x < 0 ? -Math.round(-x) : Math.round(x)) + 0;
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
// Significant bits of v, 0 < v <= 2^32.
const bitLength = (v) => (v >= 2 ** 32 ? 33 : 32 - Math.clz32(v));

// ---- bits ----------------------------------------------------------------------------------

/**
 * Writes bits most significant first into a byte array (`out`, a plain array of bytes):
 * fixed-width fields and Exp-Golomb codes, as predicted pose frames carry them.
 */
export class BitWriter {
  constructor(out = []) {
    this.out = out;
    this.byte = 0;
    this.used = 0;
  }

  #bit(bit) {
    this.byte = (this.byte << 1) | bit;
    if (++this.used === 8) {
      this.out.push(this.byte);
      this.byte = 0;
      this.used = 0;
    }
  }

  /** The low `width` bits (width <= 32) of value (taken as an unsigned 32-bit integer). */
  put(value, width) {
    const v = value >>> 0;
    for (let i = width - 1; i >= 0; --i) this.#bit((v >>> i) & 1);
  }

  /** Unsigned Exp-Golomb of order 0: n zero bits, then the n + 1 bits of value + 1. */
  putUnsigned(value) {
    const coded = (value >>> 0) + 1;
    const n = bitLength(coded) - 1;
    for (let i = 0; i < n; ++i) this.#bit(0);
    for (let i = n; i >= 0; --i) this.#bit(Math.floor(coded / 2 ** i) % 2);
  }

  /** A signed 32-bit value zigzagged (0, -1, 1, -2, ... as 0, 1, 2, 3, ...), then Exp-Golomb. */
  putSigned(value) {
    this.putUnsigned(zigzag(value));
  }

  /** Pads the last byte with zero bits. */
  flush() {
    if (this.used > 0) {
      this.out.push((this.byte << (8 - this.used)) & 0xff);
      this.byte = 0;
      this.used = 0;
    }
  }

  /** Bits putUnsigned takes for value. */
  static unsignedBits(value) {
    return 2 * bitLength((value >>> 0) + 1) - 1;
  }

  /** Bits putSigned takes for value. */
  static signedBits(value) {
    return BitWriter.unsignedBits(zigzag(value));
  }
}

/**
 * Reads what BitWriter wrote, from byte `at` of `bytes` (a Uint8Array). Every read returns null
 * past the end or on an Exp-Golomb code of more than 31 leading zeros; the reader is then of
 * no further use.
 */
export class BitReader {
  constructor(bytes, at) {
    this.bytes = bytes;
    this.at = at;
    this.bit = 0;  // bits of bytes[at] already read
  }

  #next() {
    if (this.at >= this.bytes.length) return -1;
    const bit = (this.bytes[this.at] >> (7 - this.bit)) & 1;
    if (++this.bit === 8) {
      this.bit = 0;
      ++this.at;
    }
    return bit;
  }

  /** `width` bits (width <= 32) as an unsigned integer, or null. */
  get(width) {
    let v = 0;
    for (let i = 0; i < width; ++i) {
      const bit = this.#next();
      if (bit < 0) return null;
      v = v * 2 + bit;
    }
    return v;
  }

  /** An unsigned Exp-Golomb code (0 .. 2^32 - 2), or null. */
  getUnsigned() {
    let zeros = 0;
    for (;;) {
      const bit = this.#next();
      if (bit < 0) return null;
      if (bit === 1) break;
      if (++zeros > 31) return null;  // the value would not fit 32 bits
    }
    let coded = 1;
    for (let i = 0; i < zeros; ++i) {
      const bit = this.#next();
      if (bit < 0) return null;
      coded = coded * 2 + bit;
    }
    return coded - 1;
  }

  /** A signed Exp-Golomb code (zigzag), or null. */
  getSigned() {
    const z = this.getUnsigned();
    return z === null ? null : unzigzag(z);
  }

  /** Whether the bits left in the current byte are all zero and no byte follows. */
  atPaddedEnd() {
    if (this.bit !== 0) {
      if ((this.bytes[this.at] & (0xff >> this.bit)) !== 0) return false;
      return this.at + 1 === this.bytes.length;
    }
    return this.at === this.bytes.length;
  }
}

// ---- poses ---------------------------------------------------------------------------------

// A pose {root_mm, rotations} as its 67 integers in the wire's order, and back.
function flatten(pose) {
  const values = [pose.root_mm[0], pose.root_mm[1], pose.root_mm[2]];
  for (let part = 0; part < PART_COUNT; ++part) values.push(...pose.rotations[part].slice(0, 4));
  return values;
}

function unflatten(values) {
  const rotations = [];
  for (let part = 0; part < PART_COUNT; ++part) rotations.push(values.slice(3 + 4 * part, 7 + 4 * part));
  return { root_mm: values.slice(0, 3), rotations };
}

/**
 * A pose {root_m: [x, y, z], rotations: [[x, y, z, w] x 16]} (metres; quaternions by part, as
 * format 1 gives them) in the frame's integers {root_mm: [3], rotations: [16 x [4]]}, exactly
 * as the C++ quantizePose (whose pose holds floats: every number is taken as a 32-bit float
 * first). The root is rounded to millimetres and clamped to ±(2^23 - 1) (a non-finite one is
 * 0); each rotation is normalised (a zero or non-finite one is the identity), takes of q and -q
 * the one nearer the same part's rotation in `near` (a quantized pose, the avatar's last held
 * state), or with w >= 0 when near is null, and each component is rounded in 1/1023.
 */
export function quantizePose(pose, near = null) {
  const root_mm = [];
  for (let i = 0; i < 3; ++i) {
    const mm = roundAway(Math.fround(Number(pose.root_m?.[i])) * 1000);
    root_mm.push(Number.isFinite(mm) ? clamp(mm, -ROOT_LIMIT_MM, ROOT_LIMIT_MM) : 0);
  }
  const rotations = [];
  for (let part = 0; part < PART_COUNT; ++part) {
    const r = pose.rotations?.[part] ?? [];
    let c = [0, 1, 2, 3].map((k) => Math.fround(Number(r[k])));
    const length = Math.sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    if (!Number.isFinite(length) || length < 1e-12) c = [0, 0, 0, 1];
    else c = c.map((v) => v / length);
    let side = c[3];
    if (near) {
      side = 0;
      for (let k = 0; k < 4; ++k) side += c[k] * near.rotations[part][k];
    }
    const sign = side < 0 ? -1 : 1;
    rotations.push(c.map((v) => roundAway(sign * v * ROTATION_UNITS)));
  }
  return { root_mm, rotations };
}

/**
 * The pose the integers stand for: {root_m, rotations}, the root in metres, each rotation
 * normalised, every number a 32-bit float as the C++ dequantizePose gives it.
 */
export function dequantizePose(q) {
  const root_m = q.root_mm.map((mm) => Math.fround(mm / 1000));
  const rotations = q.rotations.map((c) => {
    const length = Math.sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    const s = length > 0 ? 1 / length : 0;
    return c.map((v) => Math.fround(v * s));
  });
  return { root_m, rotations };
}

function validRotation(values, part) {
  let length2 = 0;
  for (let k = 0; k < 4; ++k) {
    const c = values[3 + 4 * part + k];
    if (c < -ROTATION_UNITS || c > ROTATION_UNITS) return false;
    length2 += c * c;
  }
  return length2 >= MIN_LENGTH2 && length2 <= MAX_LENGTH2;
}

// floor(n / d) for d > 0, exact for |n|, d < 2^53: a quotient rounded across an integer is
// corrected by its product.
function floorDiv(n, d) {
  const q = Math.floor(n / d);
  if (q * d > n) return q - 1;
  if ((q + 1) * d <= n) return q + 1;
  return q;
}

function residualBits(values, predicted) {
  let bits = 0;
  for (let k = 0; k < VALUE_COUNT; ++k) bits += BitWriter.signedBits(values[k] - predicted[k]);
  return bits;
}

// ---- history -------------------------------------------------------------------------------

/**
 * What both ends hold between frames: every avatar of the last frame (its 67 integers, `last`)
 * with its state in the frame before (`before`, or null) if it was there too and its record was
 * predicted. Never changed once made: each frame makes the next one (after()).
 */
export class PoseHistory {
  constructor() {
    this.holds = false;       // nothing held: the next frame must be a key frame
    this.seq = 0;
    this.time_ms = 0;         // of the last frame
    this.before_time_ms = 0;  // of the frame before it
    this.entries = new Map(); // avatar -> {avatar, last, before}
  }

  /** The held entry of an avatar, or null. */
  find(avatar) {
    return this.entries.get(avatar) ?? null;
  }

  /**
   * The prediction (0 none, 1 hold, 2 extrapolate) of `entry` for a frame at time_ms, as 67
   * integers (clamped to their ranges).
   */
  predict(entry, prediction, time_ms) {
    if (prediction !== EXTRAPOLATE || !entry.before) return entry.last.slice();
    const dt1 = (time_ms - this.time_ms) >>> 0;
    const dt0 = (this.time_ms - this.before_time_ms) >>> 0;
    if (dt0 === 0 || dt0 > MAX_EXTRAPOLATION_MS || dt1 > MAX_EXTRAPOLATION_MS) return entry.last.slice();
    // last + (last - before) * dt1 / dt0, rounded half up, clamped to the value's range.
    return entry.last.map((v, k) => {
      const step = floorDiv(2 * (v - entry.before[k]) * dt1 + dt0, 2 * dt0);
      return clamp(v + step, -limitOf(k), limitOf(k));
    });
  }

  /** The history after `frame` (a frame's meaning, coded against this history). */
  after(frame) {
    const next = new PoseHistory();
    next.holds = true;
    next.seq = frame.seq;
    next.time_ms = frame.time_ms;
    next.before_time_ms = this.time_ms;
    for (const a of frame.avatars) {
      const held = a.prediction !== 'none' ? this.find(a.avatar) : null;
      next.entries.set(a.avatar, { avatar: a.avatar, last: flatten(a), before: held ? held.last : null });
    }
    return next;
  }
}

const EMPTY = new PoseHistory();

// ---- encoding ------------------------------------------------------------------------------

/**
 * The bytes (Uint8Array) of a frame's meaning {time_ms, seq, key, avatars: [{avatar,
 * prediction, root_mm, rotations}]} coded against `history` (ignored for a key frame), each
 * record with the prediction it names. Throws on a prediction without the state it needs.
 * PoseStreamEncoder chooses the predictions; this writes them (a frame the decoder takes is
 * the one this writes of its meaning and the history it held).
 */
export function encodePoseStreamFrame(frame, history) {
  const base = frame.key ? EMPTY : history;
  const time = frame.time_ms >>> 0;
  const out = [];
  pushHeader(out, BinaryFrameKind.POSE, POSE_STREAM_FRAME_VERSION, frame.key ? FLAG_KEY : 0, time);
  writeVarint(out, frame.seq);
  writeVarint(out, frame.avatars.length);
  const w = new BitWriter(out);
  let previous = -1;
  for (const a of frame.avatars) {
    const prediction = PREDICTION_NAMES.indexOf(a.prediction);
    if (prediction < 0) throw new Error(`unknown prediction '${a.prediction}'`);
    const values = flatten(a);
    w.putUnsigned(a.avatar - previous - 1);
    previous = a.avatar;
    w.put(prediction, 2);
    if (prediction === NONE) {
      for (let k = 0; k < VALUE_COUNT; ++k) w.put(values[k], widthOf(k));
    } else {
      const entry = base.find(a.avatar);
      if (!entry || (prediction === EXTRAPOLATE && !entry.before)) {
        throw new Error(`avatar ${a.avatar} has no state held to ${a.prediction}`);
      }
      const predicted = base.predict(entry, prediction, time);
      for (let k = 0; k < VALUE_COUNT; ++k) w.putSigned(values[k] - predicted[k]);
    }
  }
  w.flush();
  return Uint8Array.from(out);
}

function checkPose(avatar, pose) {
  const values = flatten(pose);
  if (values.length !== VALUE_COUNT) throw new RangeError(`avatar ${avatar}: a pose is 3 + 16 x 4 integers`);
  values.forEach((v, k) => {
    if (!Number.isInteger(v) || v < -limitOf(k) || v > limitOf(k)) {
      throw new RangeError(`avatar ${avatar}: ${v} is not an integer within ±${limitOf(k)}`);
    }
  });
  for (let part = 0; part < PART_COUNT; ++part) {
    if (!validRotation(values, part)) throw new RangeError(`avatar ${avatar}: rotation ${part} is not of unit length`);
  }
}

/**
 * A session's predicted pose frames: each frame after the first is coded against the ones
 * before, which the session's decoder holds exactly. The first frame and the first after
 * reset() are key frames; the frame counter (seq) goes on across reset().
 */
export class PoseStreamEncoder {
  #history = new PoseHistory();
  #nextSeq = 0;
  #last = null;

  /** The next frame is a key frame, every avatar sent whole. */
  reset() {
    this.#history = new PoseHistory();
  }

  /** The meaning of the frame encode() last wrote (null before the first). */
  get lastFrame() {
    return this.#last;
  }

  /** What the encoder holds (the decoder holds the same after the frames it took). */
  get history() {
    return this.#history;
  }

  /**
   * Encodes exact states, [{avatar, pose: {root_mm, rotations}}] by id strictly increasing
   * (quantizePose gives a pose), as a frame at time_ms (Uint8Array). Each avatar gets the
   * prediction that takes the fewest bits (on a tie the later of extrapolate, hold, none).
   * Throws (RangeError) on ids not strictly increasing in 0..65535 or a pose not of the
   * frame's integers (each within its range, each rotation of unit length).
   */
  encode(time_ms, avatars) {
    const history = this.#history;
    const frame = { time_ms: time_ms >>> 0, seq: this.#nextSeq, key: !history.holds, avatars: [] };
    let previous = -1;
    for (const { avatar, pose } of avatars) {
      if (!Number.isInteger(avatar) || avatar <= previous || avatar > MAX_AVATAR) {
        throw new RangeError(`avatar ${avatar}: ids must be strictly increasing in 0..${MAX_AVATAR}`);
      }
      previous = avatar;
      checkPose(avatar, pose);
      const values = flatten(pose);
      let prediction = NONE;
      let best = WHOLE_BITS;
      const entry = frame.key ? null : history.find(avatar);
      if (entry) {
        for (const p of [HOLD, EXTRAPOLATE]) {
          if (p === EXTRAPOLATE && !entry.before) continue;
          const bits = residualBits(values, history.predict(entry, p, frame.time_ms));
          if (bits <= best) {
            best = bits;
            prediction = p;
          }
        }
      }
      frame.avatars.push({ avatar, prediction: PREDICTION_NAMES[prediction], ...unflatten(values) });
    }
    const bytes = encodePoseStreamFrame(frame, history);
    this.#nextSeq = (this.#nextSeq + 1) >>> 0;
    this.#history = history.after(frame);
    this.#last = frame;
    return bytes;
  }

  /**
   * Encodes a snapshot {time_ms, avatars: [{avatar, root_m, rotations}]} (as format 1 gives
   * it): the avatars sorted by id (the first of each id kept), each quantized on the side of
   * its last held state (quantizePose), as the C++ encode(PoseSnapshot).
   */
  encodeSnapshot(snapshot) {
    const sorted = [...snapshot.avatars].sort((a, b) => a.avatar - b.avatar);  // stable
    const avatars = [];
    for (const a of sorted) {
      if (avatars.length > 0 && avatars[avatars.length - 1].avatar === a.avatar) continue;
      const held = this.#history.find(a.avatar);
      avatars.push({ avatar: a.avatar, pose: quantizePose(a, held ? unflatten(held.last) : null) });
    }
    return this.encode(snapshot.time_ms, avatars);
  }
}

// ---- decoding ------------------------------------------------------------------------------

const avatarField = (i, rest) => `/avatars/${i}/${rest}`;
/** The field of a record's k-th integer: its root, or the rotation it belongs to. */
const valueField = (i, k) => avatarField(i, k < 3 ? 'root_mm' : `rotations/${Math.floor((k - 3) / 4)}`);

// The frame of `bytes` coded against `held`, and the history after it; throws a Failure.
function readFrame(bytes, maxFrameBytes, held) {
  const refused = headerRefusal(bytes, maxFrameBytes, HEADER_RULES);
  if (refused) fail(refused.code, refused.message, refused.field);
  const flags = bytes[3];
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const frame = { time_ms: view.getUint32(4, true), seq: 0, key: (flags & FLAG_KEY) !== 0, avatars: [] };
  const reader = { at: POSE_STREAM_HEADER_BYTES };
  const seq = readVarint(bytes, reader);
  if (seq === null) fail('bad_binary', 'seq is not a varint', '/seq');
  frame.seq = seq;
  const count = readVarint(bytes, reader);
  if (count === null) fail('bad_binary', 'avatar count is not a varint', '/avatars');
  if (count > MAX_POSE_STREAM_AVATARS) fail('out_of_range', `more than ${MAX_POSE_STREAM_AVATARS} avatars`, '/avatars');
  const base = frame.key ? EMPTY : held;
  if (!frame.key && (!held.holds || frame.seq !== ((held.seq + 1) >>> 0))) {
    fail('bad_reference', held.holds ? `frame ${frame.seq} does not follow ${held.seq}`
      : 'no frame held to predict from: wait for a key frame', '/seq');
  }
  const r = new BitReader(bytes, reader.at);
  let id = -1;
  for (let i = 0; i < count; ++i) {
    const delta = r.getUnsigned();
    if (delta === null) fail('bad_binary', 'avatar id cut short', avatarField(i, 'avatar'));
    id += delta + 1;
    if (id > MAX_AVATAR) fail('out_of_range', `avatar id above ${MAX_AVATAR}`, avatarField(i, 'avatar'));
    const prediction = r.get(2);
    if (prediction === null) fail('bad_binary', 'prediction cut short', avatarField(i, 'prediction'));
    if (prediction > EXTRAPOLATE) fail('bad_value', 'prediction 3 does not exist', avatarField(i, 'prediction'));
    let values;
    if (prediction === NONE) {
      values = [];
      for (let k = 0; k < VALUE_COUNT; ++k) {
        const width = widthOf(k);
        const raw = r.get(width);
        if (raw === null) fail('bad_binary', 'pose cut short', valueField(i, k));
        const value = raw >= 2 ** (width - 1) ? raw - 2 ** width : raw;  // two's complement
        if (value < -limitOf(k)) fail('out_of_range', 'a value beyond its range', valueField(i, k));
        values.push(value);
      }
    } else {
      const entry = base.find(id);
      if (!entry || (prediction === EXTRAPOLATE && !entry.before)) {
        fail('bad_reference', `avatar ${id} has no state held to ${PREDICTION_NAMES[prediction]}`,
          avatarField(i, 'prediction'));
      }
      values = base.predict(entry, prediction, frame.time_ms);
      for (let k = 0; k < VALUE_COUNT; ++k) {
        const residual = r.getSigned();
        if (residual === null) fail('bad_binary', 'residuals cut short', valueField(i, k));
        const value = values[k] + residual;
        if (value < -limitOf(k) || value > limitOf(k)) {
          fail('out_of_range', 'a value beyond its range', valueField(i, k));
        }
        values[k] = value;
      }
    }
    for (let part = 0; part < PART_COUNT; ++part) {
      if (!validRotation(values, part)) {
        fail('out_of_range', 'not a unit quaternion in 1/1023', avatarField(i, `rotations/${part}`));
      }
    }
    frame.avatars.push({ avatar: id, prediction: PREDICTION_NAMES[prediction], ...unflatten(values) });
  }
  if (!r.atPaddedEnd()) fail('bad_binary', 'bytes or bits after the last avatar', '/avatars');
  return { frame, next: base.after(frame) };
}

/**
 * The client's end of a session's predicted pose frames. decode(data) takes a frame
 * (ArrayBuffer, typed array or DataView) and answers {ok: true, frame: {time_ms, seq, key,
 * avatars: [{avatar, prediction: 'none' | 'hold' | 'extrapolate', root_mm, rotations}]}} or
 * {ok: false, error: {code, message, field}}. A refused frame changes nothing held; a frame
 * that does not follow the one held is refused (bad_reference) until the next key frame.
 * Never throws.
 */
export class PoseStreamDecoder {
  #history = EMPTY;

  /** Whether a frame is held (else only a key frame is taken). */
  get holds() {
    return this.#history.holds;
  }

  /** What the decoder holds: a PoseHistory, replaced (never changed) by each frame taken. */
  get history() {
    return this.#history;
  }

  decode(data, maxFrameBytes = 1 << 20) {
    try {
      const { frame, next } = readFrame(asBytes(data), maxFrameBytes, this.#history);
      this.#history = next;
      return { ok: true, frame };
    } catch (e) {
      if (e instanceof Failure) return { ok: false, error: e.error };
      return { ok: false, error: { code: 'internal', message: `decoder failure: ${e.message}`, field: '' } };
    }
  }
}
