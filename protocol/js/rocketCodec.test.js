// Runs the shared rocket event vectors (protocol/vectors/rockets.json) and mutations of them
// through the JS codec.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { BinaryFrameKind, binaryFrameKind } from './frameHeader.js';
import { decodeServerMessage } from './codec.js';
import { decodeRocketEvents, encodeRocketEvents } from './rocketCodec.js';

const load = (file) => JSON.parse(readFileSync(new URL(`../vectors/${file}`, import.meta.url), 'utf8'));
const vectors = load('rockets.json');

for (const vector of vectors) {
  test(`rockets.json: ${vector.name}`, () => {
    const bytes = Buffer.from(vector.encoded, 'base64');
    const result = decodeRocketEvents(bytes);
    if (vector.valid) {
      assert.equal(result.ok, true, JSON.stringify(result.error));
      assert.deepEqual(result.value, vector.decoded);
      assert.equal(binaryFrameKind(bytes), BinaryFrameKind.ROCKETS);
      assert.deepEqual(Buffer.from(encodeRocketEvents(vector.decoded)), bytes);
    } else {
      assert.equal(result.ok, false, 'an invalid vector decoded');
      assert.equal(result.error.code, vector.error.code, result.error.message);
      assert.equal(result.error.field, vector.error.field);
    }
  });
}

test('the vectors hold every kind of record and refuse a frame at every check', () => {
  const valid = vectors.filter((v) => v.valid).map((v) => v.decoded);
  const outcomes = new Set(valid.flatMap((f) => f.ended.map((e) => e.outcome)));
  assert.deepEqual([...outcomes].sort(), ['expired', 'hit', 'obstacle']);
  assert.ok(valid.some((f) => f.launched.length > 0 && f.ended.length > 0 && f.health.length > 0));
  const checks = new Set(vectors.filter((v) => !v.valid).map((v) => `${v.error.code} ${v.error.field.replace(/\/\d+\//, '/i/')}`));
  for (const list of ['launched', 'ended', 'health']) assert.ok(checks.has(`bad_binary /${list}`), list);
  for (const field of ['rocket', 'shooter', 'position_m/0', 'position_m/1', 'position_m/2', 'velocity_mps/0',
    'velocity_mps/1', 'velocity_mps/2', 'life_ms']) {
    assert.ok(checks.has(`bad_binary /launched/i/${field}`), field);
    assert.ok(checks.has(`out_of_range /launched/i/${field}`), field);
  }
  for (const field of ['rocket', 'outcome', 'position_m/0', 'position_m/1', 'position_m/2', 'avatar', 'part', 'damage']) {
    assert.ok(checks.has(`bad_binary /ended/i/${field}`), field);
    assert.ok(checks.has(`${field === 'outcome' ? 'bad_value' : 'out_of_range'} /ended/i/${field}`), field);
  }
  for (const field of ['avatar', 'health']) {
    assert.ok(checks.has(`bad_binary /health/i/${field}`), field);
    assert.ok(checks.has(`out_of_range /health/i/${field}`), field);
  }
  for (const field of ['/launched/i/rocket', '/ended/i/rocket', '/health/i/avatar', '/flags']) {
    assert.ok(checks.has(`bad_value ${field}`), field);
  }
});

// The frame's records are the events meaning's launched, ended and health lists, as codec.js
// gives them for a JSON events message (key order too, so the page can take either).
test('the records are what codec.js decodes from an events message', () => {
  const vector = load('server.json').find((v) => v.name === 'every kind of event in one tick');
  const events = decodeServerMessage(vector.encoded);
  assert.equal(events.ok, true, JSON.stringify(events.error));
  const m = events.message;
  const frame = {
    time_ms: m.time_ms,
    launched: m.launched,
    ended: [...m.ended].sort((a, b) => a.rocket - b.rocket),  // a frame's lists go by id
    health: m.health,
  };
  const result = decodeRocketEvents(encodeRocketEvents(frame));
  assert.equal(result.ok, true, JSON.stringify(result.error));
  assert.equal(JSON.stringify(result.value), JSON.stringify(frame));
});

test('the decoder reads a frame inside a larger buffer at its offset', () => {
  const vector = vectors.find((v) => v.valid && v.decoded.launched.length > 1 && v.decoded.health.length > 1);
  const frame = Buffer.from(vector.encoded, 'base64');
  const padded = new Uint8Array(frame.length + 7);
  padded.set(frame, 3);
  const result = decodeRocketEvents(padded.subarray(3, 3 + frame.length));
  assert.equal(result.ok, true, JSON.stringify(result.error));
  assert.deepEqual(result.value, vector.decoded);
  assert.deepEqual(decodeRocketEvents(new DataView(padded.buffer, 3, frame.length)).value, vector.decoded);
});

test('a frame above the limit is refused before anything else is read', () => {
  const result = decodeRocketEvents(new Uint8Array(20), 16);
  assert.equal(result.ok, false);
  assert.equal(result.error.code, 'frame_too_large');
  assert.equal(result.error.field, '');
});

test('the encoder rounds to the wire units and clamps to the ranges', () => {
  const frame = {
    time_ms: 7,
    launched: [{ rocket: 1, shooter: 70000, position_m: [0.0004, -0.0015, 2000], velocity_mps: [1.0006, -3000, 0], life_ms: 700000 }],
    ended: [{ rocket: 2, outcome: 'hit', position_m: [0, 0, 0], avatar: 3, part: 'head', damage: 12.34 }],
    health: [{ avatar: 3, health: -5 }],
  };
  const result = decodeRocketEvents(encodeRocketEvents(frame));
  assert.equal(result.ok, true, JSON.stringify(result.error));
  assert.deepEqual(result.value.launched[0], {
    rocket: 1, shooter: 65535, position_m: [0, -0.002, 1000], velocity_mps: [1.001, -1000, 0], life_ms: 600000,
  });
  assert.equal(result.value.ended[0].damage, 12.3);
  assert.equal(result.value.health[0].health, 0);
  assert.throws(() => encodeRocketEvents({ ...frame, ended: [{ ...frame.ended[0], part: 'tail' }] }), /body part/);
});

// Seeded mutations of the valid frames (bytes deleted, inserted, replaced): the decoder
// answers, never throws, and a frame it takes is in its shortest form, so it re-encodes to its
// bytes (as tests/protocol/FuzzTest.cpp checks of the C++ codec).
test('random mutations of rocket event frames never throw and re-encode', () => {
  let seed = 11;
  const next = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed;
  };
  const frames = vectors.filter((v) => v.valid).map((v) => [...Buffer.from(v.encoded, 'base64')]);
  let decoded = 0;
  for (let i = 0; i < 20000; ++i) {
    const bytes = frames[next() % frames.length].slice();
    const edits = 1 + (next() % 4);
    for (let e = 0; e < edits; ++e) {
      const at = next() % (bytes.length + 1);
      const byte = next() % 256;
      const op = next() % 4;
      if (op === 0) bytes.splice(at, 1);
      else if (op === 1) bytes.splice(at, 0, byte);
      else if (op === 2 && at < bytes.length) bytes[at] = byte;
      else if (op === 3) bytes.length = at;  // cut short
    }
    const frame = Uint8Array.from(bytes);
    const result = decodeRocketEvents(frame);
    assert.equal(typeof result.ok, 'boolean');
    if (result.ok) {
      ++decoded;
      assert.deepEqual(encodeRocketEvents(result.value), frame);
    } else {
      assert.equal(typeof result.error.code, 'string');
      assert.equal(typeof result.error.field, 'string');
      assert.notEqual(result.error.code, 'internal', result.error.message);
    }
  }
  assert.ok(decoded > 100, `only ${decoded} mutations decoded`);
});
