// Runs the shared continuation vectors (protocol/vectors/continuations.json) and mutations of
// them through the JS codec.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { decodeContinuations, encodeContinuations } from './continuationCodec.js';
import { BinaryFrameKind, binaryFrameKind } from './frameHeader.js';

const load = (file) => JSON.parse(readFileSync(new URL(`../vectors/${file}`, import.meta.url), 'utf8'));
const vectors = load('continuations.json');

for (const vector of vectors) {
  test(`continuations.json: ${vector.name}`, () => {
    const bytes = Buffer.from(vector.encoded, 'base64');
    const result = decodeContinuations(bytes);
    if (vector.valid) {
      assert.equal(result.ok, true, JSON.stringify(result.error));
      assert.deepEqual(result.value, vector.decoded);
      assert.equal(binaryFrameKind(bytes), BinaryFrameKind.CONTINUATIONS);
      assert.deepEqual(Buffer.from(encodeContinuations(vector.decoded)), bytes);
    } else {
      assert.equal(result.ok, false, 'an invalid vector decoded');
      assert.equal(result.error.code, vector.error.code, result.error.message);
      assert.equal(result.error.field, vector.error.field);
    }
  });
}

test('binaryFrameKind tells pose frames from continuations, and -1 for what is no Feint frame', () => {
  const pose = load('pose.json').find((v) => v.valid);
  assert.equal(binaryFrameKind(Buffer.from(pose.encoded, 'base64')), BinaryFrameKind.POSE);
  const frame = encodeContinuations({ time_ms: 5, continuations: [] });
  assert.equal(binaryFrameKind(frame.buffer), BinaryFrameKind.CONTINUATIONS);
  assert.equal(binaryFrameKind(new DataView(frame.buffer)), BinaryFrameKind.CONTINUATIONS);
  assert.equal(binaryFrameKind(new Uint8Array([0x46])), -1);
  assert.equal(binaryFrameKind(new Uint8Array([0x47, 2, 1, 0])), -1);
});

test('the decoder reads a frame inside a larger buffer at its offset', () => {
  const vector = vectors.find((v) => v.valid && v.decoded.continuations.length > 1);
  const frame = Buffer.from(vector.encoded, 'base64');
  const padded = new Uint8Array(frame.length + 7);
  padded.set(frame, 3);
  const result = decodeContinuations(padded.subarray(3, 3 + frame.length));
  assert.equal(result.ok, true, JSON.stringify(result.error));
  assert.deepEqual(result.value, vector.decoded);
});

test('a frame above the limit is refused before anything else is read', () => {
  const result = decodeContinuations(new Uint8Array(20), 16);
  assert.equal(result.ok, false);
  assert.equal(result.error.code, 'frame_too_large');
  assert.equal(result.error.field, '');
});

// Seeded mutations of the valid frames (bytes deleted, inserted, replaced): the decoder
// answers, never throws, and a frame it takes is in its shortest form, so it re-encodes to its
// bytes (as tests/protocol/FuzzTest.cpp checks of the C++ codec).
test('random mutations of continuation frames never throw and re-encode', () => {
  let seed = 7;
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
      const op = next() % 3;
      if (op === 0) bytes.splice(at, 1);
      else if (op === 1) bytes.splice(at, 0, byte);
      else if (at < bytes.length) bytes[at] = byte;
    }
    const frame = Uint8Array.from(bytes);
    const result = decodeContinuations(frame);
    assert.equal(typeof result.ok, 'boolean');
    if (result.ok) {
      ++decoded;
      assert.deepEqual(encodeContinuations(result.value), frame);
    } else {
      assert.equal(typeof result.error.code, 'string');
      assert.equal(typeof result.error.field, 'string');
    }
  }
  assert.ok(decoded > 100, `only ${decoded} mutations decoded`);
});
