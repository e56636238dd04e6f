// Runs the shared pose vectors (protocol/vectors/pose.json) and accuracy checks.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { decodePoseSnapshot, encodePoseSnapshot, packRotation, unpackRotation } from './poseCodec.js';

const vectors = JSON.parse(readFileSync(new URL('../vectors/pose.json', import.meta.url), 'utf8'));

for (const vector of vectors) {
  test(`pose.json: ${vector.name}`, () => {
    const bytes = Buffer.from(vector.encoded, 'base64');
    const result = decodePoseSnapshot(bytes);
    if (vector.valid) {
      assert.equal(result.ok, true, JSON.stringify(result.error));
      assert.deepEqual(result.snapshot, vector.decoded);
      assert.deepEqual(Buffer.from(encodePoseSnapshot(vector.decoded)), bytes);
    } else {
      assert.equal(result.ok, false);
      assert.equal(result.error.code, vector.error.code);
      assert.equal(result.error.field, vector.error.field);
    }
  });
}

test('smallest-three rotations are within 0.25 degrees', () => {
  let seed = 7;
  const random = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648 * 2 - 1;
  };
  let worst = 0;
  for (let i = 0; i < 20000; ++i) {
    const q = [random(), random(), random(), random()];
    const n = Math.hypot(...q);
    if (n < 1e-3) continue;
    const u = q.map((c) => c / n);
    const r = unpackRotation(packRotation(u));
    const dot = Math.abs(u[0] * r[0] + u[1] * r[1] + u[2] * r[2] + u[3] * r[3]);
    worst = Math.max(worst, 2 * Math.acos(Math.min(1, dot)));
  }
  assert.ok(worst < 0.25 * Math.PI / 180, `worst error ${worst} rad`);
});
