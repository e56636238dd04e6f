// Binary rocket event frames (protocol/README.md, "Rocket events (version 5)"): a tick's rocket
// launches, rocket ends and health changes. Encode and decode, with the same layout and
// validation, in the same order, as the C++ codec (protocol/cpp/src/RocketCodec.cpp).

import { Failure, fail } from './failure.js';
import { BinaryFrameKind, headerRefusal, pushHeader } from './frameHeader.js';
import { MAX_U32, PART_NAMES, ROCKET_OUTCOME_NAMES } from './messages.js';
import { asBytes, readVarint, unzigzag, writeVarint, zigzag } from './varint.js';

/** Bytes of a rocket event frame's fixed header (magic, kind, format, flags, time). */
export const ROCKET_HEADER_BYTES = 8;
const VERSION = 1;
const MAX_ID16 = 65535;
const MAX_MM = 1000000;
const MAX_LIFE_MS = 600000;
const MAX_HEALTH = 1000000;
const METRES = 1000;
const HEALTH = 10;
const HIT = 0;
// The fewest bytes a record takes (one a varint): a count beyond what is left cannot be right.
const MIN_LAUNCH_BYTES = 9;
const MIN_END_BYTES = 5;
const MIN_HEALTH_BYTES = 2;

const error = (code, message, field) => ({ ok: false, error: { code, message, field } });
const HEADER_RULES = {
  kind: BinaryFrameKind.ROCKETS,
  format: VERSION,
  minBytes: ROCKET_HEADER_BYTES + 3, // the header and the three counts, one byte each at least
  tooShort: 'shorter than the rocket events header',
  otherKind: 'not a rocket events frame',
  otherFormat: 'rocket events frame of another format version',
};


function varint(bytes, reader, field) {
  const v = readVarint(bytes, reader);
  if (v === null) fail('bad_binary', 'not a varint', field);
  return v;
}

function bounded(bytes, reader, field, max, what) {
  const v = varint(bytes, reader, field);
  if (v > max) fail('out_of_range', `${what} above ${max}`, field);
  return v;
}

// Three zigzag varints, each within ±1 000 000 (mm or mm/s), as metres (or m/s).
function vector(bytes, reader, field) {
  const out = [];
  for (let k = 0; k < 3; ++k) {
    const v = unzigzag(varint(bytes, reader, `${field}/${k}`));
    if (v < -MAX_MM || v > MAX_MM) fail('out_of_range', `beyond ±${MAX_MM}`, `${field}/${k}`);
    out.push(v / METRES);
  }
  return out;
}

// A list's count, checked against the bytes left: every record takes `minBytes` at least.
function count(bytes, reader, list, minBytes, what) {
  const n = readVarint(bytes, reader);
  if (n === null) fail('bad_binary', 'the count is not a varint', `/${list}`);
  if (n > Math.floor((bytes.length - reader.at) / minBytes)) {
    fail('bad_binary', `length does not match ${n} ${what}`, `/${list}`);
  }
  return n;
}

// A record's id: the previous one's plus its delta (the first's is its delta), strictly
// increasing, at most max.
function nextId(bytes, reader, field, i, previous, max, orderMessage) {
  const delta = varint(bytes, reader, field);
  const id = previous + delta;
  if (id > max) fail('out_of_range', `id above ${max}`, field);
  if (i > 0 && delta === 0) fail('bad_value', orderMessage, field);
  return id;
}

function readLaunches(bytes, reader, frame) {
  const n = count(bytes, reader, 'launched', MIN_LAUNCH_BYTES, 'launches');
  let rocket = 0;
  for (let i = 0; i < n; ++i) {
    const at = `/launched/${i}`;
    rocket = nextId(bytes, reader, `${at}/rocket`, i, rocket, MAX_U32, 'rockets must be in increasing order');
    const shooter = bounded(bytes, reader, `${at}/shooter`, MAX_ID16, 'player id');
    const position = vector(bytes, reader, `${at}/position_m`);
    const velocity = vector(bytes, reader, `${at}/velocity_mps`);
    const life = bounded(bytes, reader, `${at}/life_ms`, MAX_LIFE_MS, 'life (ms)');
    frame.launched.push({ rocket, shooter, position_m: position, velocity_mps: velocity, life_ms: life });
  }
}

function readEnds(bytes, reader, frame) {
  const n = count(bytes, reader, 'ended', MIN_END_BYTES, 'ends');
  let rocket = 0;
  for (let i = 0; i < n; ++i) {
    const at = `/ended/${i}`;
    rocket = nextId(bytes, reader, `${at}/rocket`, i, rocket, MAX_U32, 'rockets must be in increasing order');
    const how = varint(bytes, reader, `${at}/outcome`);
    if (how >= ROCKET_OUTCOME_NAMES.length) fail('bad_value', 'unknown outcome', `${at}/outcome`);
    const end = { rocket, outcome: ROCKET_OUTCOME_NAMES[how], position_m: vector(bytes, reader, `${at}/position_m`) };
    if (how === HIT) {
      end.avatar = bounded(bytes, reader, `${at}/avatar`, MAX_ID16, 'avatar id');
      end.part = PART_NAMES[bounded(bytes, reader, `${at}/part`, PART_NAMES.length - 1, 'body part')];
      end.damage = bounded(bytes, reader, `${at}/damage`, MAX_HEALTH, 'damage') / HEALTH;
    }
    frame.ended.push(end);
  }
}

function readHealth(bytes, reader, frame) {
  const n = count(bytes, reader, 'health', MIN_HEALTH_BYTES, 'health changes');
  let avatar = 0;
  for (let i = 0; i < n; ++i) {
    const at = `/health/${i}`;
    avatar = nextId(bytes, reader, `${at}/avatar`, i, avatar, MAX_ID16,
      'one health record an avatar, in increasing order');
    const health = bounded(bytes, reader, `${at}/health`, MAX_HEALTH, 'health') / HEALTH;
    frame.health.push({ avatar, health });
  }
}

/**
 * Decodes a rocket event frame (ArrayBuffer, typed array or DataView) into its meaning:
 * {ok: true, value: {time_ms, launched: [{rocket, shooter, position_m, velocity_mps, life_ms}],
 * ended: [{rocket, outcome, position_m, avatar?, part?, damage?}], health: [{avatar, health}]}}
 * (the records as codec.js gives an events message's lists) or
 * {ok: false, error: {code, message, field}}. Never throws.
 */
export function decodeRocketEvents(data, maxFrameBytes = 1 << 20) {
  const bytes = asBytes(data);
  const refused = headerRefusal(bytes, maxFrameBytes, HEADER_RULES);
  if (refused) return { ok: false, error: refused };
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const frame = { time_ms: view.getUint32(4, true), launched: [], ended: [], health: [] };
  const reader = { at: ROCKET_HEADER_BYTES };
  try {
    readLaunches(bytes, reader, frame);
    readEnds(bytes, reader, frame);
    readHealth(bytes, reader, frame);
  } catch (e) {
    if (e instanceof Failure) return { ok: false, error: e.error };
    return error('internal', `decoder failure: ${e.message}`, '');
  }
  if (reader.at !== bytes.length) {
    return error('bad_binary', 'bytes after the last health record', '/health');
  }
  return { ok: true, value: frame };
}

// A value in SI units as the wire's integer: rounded half away from zero (as codec.js and C++
// std::round), clamped to [lo, hi]; what is not a number is 0.
function wire(value, scale, lo, hi) {
  if (typeof value !== 'number' || Number.isNaN(value)) return 0;
  const x = value * scale;
  const q = x < 0 ? -Math.round(-x) : Math.round(x);
  return Math.min(hi, Math.max(lo, q));
}

function writeVector(out, v) {
  for (let k = 0; k < 3; ++k) writeVarint(out, zigzag(wire(v[k], METRES, -MAX_MM, MAX_MM)));
}

function nameIndex(names, name, what) {
  const index = names.indexOf(name);
  if (index < 0) throw new Error(`unknown ${what} '${name}'`);
  return index;
}

/**
 * Encodes a frame's meaning (see decodeRocketEvents) as a rocket event frame (Uint8Array).
 * Values are rounded to the wire's units and clamped to its ranges; each list must be in
 * increasing id order (as decodeRocketEvents gives them). Throws on an outcome or a body part
 * that has no name in the protocol.
 */
export function encodeRocketEvents(frame) {
  const out = [];
  pushHeader(out, BinaryFrameKind.ROCKETS, VERSION, 0, frame.time_ms);
  writeVarint(out, frame.launched.length);
  let rocket = 0;
  for (const r of frame.launched) {
    const id = wire(r.rocket, 1, 0, MAX_U32);
    writeVarint(out, id - rocket);
    rocket = id;
    writeVarint(out, wire(r.shooter, 1, 0, MAX_ID16));
    writeVector(out, r.position_m);
    writeVector(out, r.velocity_mps);
    writeVarint(out, wire(r.life_ms, 1, 0, MAX_LIFE_MS));
  }
  writeVarint(out, frame.ended.length);
  rocket = 0;
  for (const e of frame.ended) {
    const id = wire(e.rocket, 1, 0, MAX_U32);
    writeVarint(out, id - rocket);
    rocket = id;
    const how = nameIndex(ROCKET_OUTCOME_NAMES, e.outcome, 'outcome');
    writeVarint(out, how);
    writeVector(out, e.position_m);
    if (how === HIT) {
      writeVarint(out, wire(e.avatar, 1, 0, MAX_ID16));
      writeVarint(out, nameIndex(PART_NAMES, e.part, 'body part'));
      writeVarint(out, wire(e.damage, HEALTH, 0, MAX_HEALTH));
    }
  }
  writeVarint(out, frame.health.length);
  let avatar = 0;
  for (const h of frame.health) {
    const id = wire(h.avatar, 1, 0, MAX_ID16);
    writeVarint(out, id - avatar);
    avatar = id;
    writeVarint(out, wire(h.health, HEALTH, 0, MAX_HEALTH));
  }
  return Uint8Array.from(out);
}
