// Runs the shared predicted pose frame vectors (protocol/vectors/pose-stream.json), round trips
// of random motions, the codec's edge cases and mutations of the vectors through the JS codec.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import {
  BitReader, BitWriter, PoseHistory, PoseStreamDecoder, PoseStreamEncoder, ROOT_LIMIT_MM,
  dequantizePose, encodePoseStreamFrame, quantizePose,
} from './poseStreamCodec.js';
import { BinaryFrameKind, binaryFrameKind } from './frameHeader.js';

const sequences = JSON.parse(readFileSync(new URL('../vectors/pose-stream.json', import.meta.url), 'utf8'));
const bytesOf = (frame) => Buffer.from(frame.encoded, 'base64');
const PARTS = 16;

// Seeded: the same numbers every run.
function random(seed) {
  let s = seed;
  return () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s / 2147483648;
  };
}

for (const sequence of sequences) {
  test(`pose-stream.json: ${sequence.name}`, () => {
    const decoder = new PoseStreamDecoder();
    sequence.frames.forEach((frame, i) => {
      const held = decoder.history;
      const bytes = bytesOf(frame);
      const result = decoder.decode(bytes);
      if (frame.valid) {
        assert.equal(result.ok, true, `frame ${i}: ${JSON.stringify(result.error)}`);
        assert.deepEqual(result.frame, frame.decoded, `frame ${i}`);
        assert.equal(binaryFrameKind(bytes), BinaryFrameKind.POSE);
        // Whatever the encoder chose, the frame is the one its meaning and the history make.
        assert.deepEqual(Buffer.from(encodePoseStreamFrame(frame.decoded, held)), bytes, `frame ${i}`);
      } else {
        assert.equal(result.ok, false, `frame ${i} (${frame.name}) decoded`);
        assert.equal(result.error.code, frame.error.code, `${frame.name}: ${result.error.message}`);
        assert.equal(result.error.field, frame.error.field, frame.name);
        assert.equal(decoder.history, held, `${frame.name}: the refusal changed what is held`);
      }
    });
    if (sequence.encodes) {
      const encoder = new PoseStreamEncoder();
      sequence.frames.forEach((frame, i) => {
        assert.equal(frame.valid, true);
        if (i > 0 && frame.decoded.key) encoder.reset();
        const avatars = frame.decoded.avatars.map((a) => ({ avatar: a.avatar, pose: { root_mm: a.root_mm, rotations: a.rotations } }));
        assert.deepEqual(Buffer.from(encoder.encode(frame.decoded.time_ms, avatars)), bytesOf(frame), `frame ${i}`);
        assert.deepEqual(encoder.lastFrame, frame.decoded);
      });
    }
  });
}

test('the vectors hold every prediction and refuse a frame at every check', () => {
  const frames = sequences.flatMap((s) => s.frames);
  const valid = frames.filter((f) => f.valid).map((f) => f.decoded);
  const made = new Set(valid.flatMap((f) => f.avatars.map((a) => `${f.key ? 'key' : 'next'} ${a.prediction}`)));
  assert.deepEqual([...made].sort(), ['key none', 'next extrapolate', 'next hold', 'next none']);
  assert.ok(sequences.filter((s) => s.encodes).length >= 10);
  const checks = new Set(frames.filter((f) => !f.valid).map((f) => `${f.error.code} ${f.error.field.replace(/\/\d+/g, '/i')}`));
  for (const check of ['bad_binary ', 'bad_binary /magic', 'bad_binary /kind', 'unsupported_version /version',
    'bad_value /flags', 'bad_binary /seq', 'bad_binary /avatars', 'out_of_range /avatars', 'bad_reference /seq',
    'bad_binary /avatars/i/avatar', 'out_of_range /avatars/i/avatar', 'bad_binary /avatars/i/prediction',
    'bad_value /avatars/i/prediction', 'bad_reference /avatars/i/prediction', 'bad_binary /avatars/i/root_mm',
    'out_of_range /avatars/i/root_mm', 'out_of_range /avatars/i/rotations/i']) {
    assert.ok(checks.has(check), check);
  }
  // Each sequence of refusals takes a frame after one: what it holds did not change.
  for (const s of sequences.filter((x) => !x.encodes)) {
    assert.ok(s.frames.some((f, i) => f.valid && i > 0 && !s.frames[i - 1].valid), s.name);
  }
});

// ---- motions -------------------------------------------------------------------------------

const angleAxis = (angle, axis) => {
  const n = Math.hypot(...axis);
  const s = Math.sin(angle / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
};
// A walking figure (tests/protocol/PoseStreamCodecTest.cpp's), t in seconds; with `flip`,
// every quaternion the source gives is negated (the same rotation).
function walking(avatar, t, flip = false) {
  const heading = 0.2 * t + avatar;
  const rotations = [angleAxis(heading, [0, 1, 0])];
  for (let p = 1; p < PARTS; ++p) {
    rotations.push(angleAxis(0.7 * Math.sin(6.2 * t + 0.4 * p) / (1 + 0.1 * p), [1, 0.3 * p, 0.1 * (p % 3)]));
  }
  return {
    avatar,
    root_m: [avatar * 2 + 1.4 * t * Math.sin(heading), 0.95 + 0.03 * Math.sin(6 * t), 1.4 * t * Math.cos(heading)],
    rotations: flip ? rotations.map((q) => q.map((c) => -c)) : rotations,
  };
}
const angleDeg = (a, b) => {
  const d = Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
  return 2 * Math.acos(d) * 180 / Math.PI;
};

test('a walking crowd goes through exactly, within 0.12 degrees and a millimetre, in fewer bytes the higher the rate', () => {
  const next = random(3);
  let coarser = 72;  // format 1's bytes an avatar
  for (const period of [100, 50, 33]) {
    const encoder = new PoseStreamEncoder();
    const decoder = new PoseStreamDecoder();
    let bytes = 0;
    let frames = 0;
    let worstDeg = 0;
    let worstMm = 0;
    for (let t = 0; t <= 6000; t += period) {
      const avatars = Array.from({ length: 20 }, (_, i) => walking(3 * i + 1, t / 1000, next() < 0.1));
      const frame = encoder.encodeSnapshot({ time_ms: t, avatars });
      const result = decoder.decode(frame);
      assert.equal(result.ok, true, JSON.stringify(result.error));
      assert.deepEqual(result.frame, encoder.lastFrame);
      assert.equal(result.frame.key, t === 0);
      result.frame.avatars.forEach((a, i) => {
        const back = dequantizePose(a);
        const sent = avatars[i];
        worstMm = Math.max(worstMm, 1000 * Math.hypot(...back.root_m.map((v, k) => v - Math.fround(sent.root_m[k]))));
        back.rotations.forEach((q, p) => { worstDeg = Math.max(worstDeg, angleDeg(q, sent.rotations[p])); });
        if (t > 0) assert.notEqual(a.prediction, 'none');  // a negated source costs nothing
      });
      if (t > 2 * period) {
        bytes += frame.length;
        ++frames;
      }
    }
    const perAvatar = bytes / (frames * 20);
    assert.ok(perAvatar < coarser, `period ${period} ms: ${perAvatar} bytes an avatar`);
    coarser = perAvatar;
    assert.ok(worstDeg <= 0.12, `worst ${worstDeg} degrees`);
    assert.ok(worstMm <= 0.9, `worst ${worstMm} mm`);
  }
});

// The rotations of a held entry's 67 integers, as quantizePose takes them.
const heldRotations = (entry) => ({
  rotations: Array.from({ length: PARTS }, (_, p) => entry.last.slice(3 + 4 * p, 7 + 4 * p)),
});

// Random exact states: roots anywhere in range (some at its ends), rotations random, avatars
// coming and going, frames at any spacing (beyond 60 s, across the clock's wrap), resets.
test('random motions round-trip exactly with every prediction, and the decoder holds what the encoder holds', () => {
  const next = random(5);
  const counts = { none: 0, hold: 0, extrapolate: 0 };
  for (let run = 0; run < 40; ++run) {
    const encoder = new PoseStreamEncoder();
    const decoder = new PoseStreamDecoder();
    const state = new Map();
    let t = Math.floor(next() * 2 ** 32);
    for (let f = 0; f < 15; ++f) {
      t = (t + [0, 1, 33, 100, 250, 60000, 60001, 2 ** 32 - 7][Math.floor(next() * 8)]) >>> 0;
      const avatars = [];
      for (const avatar of [0, 1, 2, 9, 300, 65535]) {
        if (next() < 0.15) {
          state.delete(avatar);
          continue;
        }
        let s = state.get(avatar);
        if (!s || next() < 0.05) {
          s = {
            root: [0, 1, 2].map(() => Math.round((next() * 2 - 1) * (next() < 0.2 ? ROOT_LIMIT_MM : 50000))),
            v: [0, 1, 2].map(() => Math.round((next() * 2 - 1) * 2000)),
            rotations: Array.from({ length: PARTS }, () => [0, 1, 2, 3].map(() => next() * 2 - 1)),
            w: Array.from({ length: PARTS }, () => [0, 1, 2, 3].map(() => (next() * 2 - 1) * 0.03)),
          };
        } else {
          s = {
            ...s,
            root: s.root.map((x, k) => Math.max(-ROOT_LIMIT_MM, Math.min(ROOT_LIMIT_MM, x + s.v[k] + Math.round((next() * 2 - 1) * 20)))),
            rotations: s.rotations.map((q, p) => q.map((c, k) => c + s.w[p][k])),
          };
        }
        state.set(avatar, s);
        const held = encoder.history.find(avatar);
        const pose = quantizePose({ root_m: [0, 0, 0], rotations: s.rotations }, held ? heldRotations(held) : null);
        avatars.push({ avatar, pose: { ...pose, root_mm: s.root.slice() } });
      }
      if (next() < 0.1) encoder.reset();
      const before = decoder.history;
      const bytes = encoder.encode(t, avatars);
      const result = decoder.decode(bytes);
      assert.equal(result.ok, true, JSON.stringify(result.error));
      assert.deepEqual(result.frame, encoder.lastFrame);
      assert.deepEqual(result.frame.avatars.map((a) => ({ avatar: a.avatar, pose: { root_mm: a.root_mm, rotations: a.rotations } })), avatars);
      assert.deepEqual(Buffer.from(encodePoseStreamFrame(result.frame, before)), Buffer.from(bytes));
      assert.deepEqual(decoder.history, encoder.history);
      for (const a of result.frame.avatars) ++counts[a.prediction];
    }
  }
  assert.ok(counts.none > 50 && counts.hold > 50 && counts.extrapolate > 50, JSON.stringify(counts));
});

// ---- the codec's edges ---------------------------------------------------------------------

test('the encoder picks the fewest bits, a tie going to the later of extrapolate, hold, none', () => {
  const rotations = Array.from({ length: PARTS }, () => [0, 0, 0, 1023]);
  const turned = Array.from({ length: PARTS }, () => [1023, 0, 0, 0]);
  const at = (root_mm, r = rotations) => [{ avatar: 3, pose: { root_mm, rotations: r } }];
  const encoder = new PoseStreamEncoder();
  const decoder = new PoseStreamDecoder();
  const predictionOf = (t, root, r) => decoder.decode(encoder.encode(t, at(root, r))).frame.avatars[0].prediction;
  assert.equal(predictionOf(0, [0, 0, 0]), 'none');
  assert.equal(predictionOf(100, [0, 0, 0]), 'hold');          // no state before: hold or none
  assert.equal(predictionOf(200, [0, 0, 0]), 'extrapolate');   // standing still: a tie
  assert.equal(predictionOf(300, [100, 0, 0]), 'extrapolate'); // from rest: a tie again
  assert.equal(predictionOf(400, [200, 0, 0]), 'extrapolate'); // 100 mm a frame
  assert.equal(predictionOf(500, [200, 0, 0]), 'hold');        // stopped
  assert.equal(predictionOf(600, [-ROOT_LIMIT_MM, ROOT_LIMIT_MM, 0]), 'extrapolate');  // a jump: 163 bits, a tie
  assert.equal(predictionOf(700, [0, 0, 0], turned), 'none');  // a jump and a turn: above 776 bits
  encoder.reset();
  const key = decoder.decode(encoder.encode(800, at([1, 2, 3]))).frame;
  assert.deepEqual([key.key, key.seq, key.avatars[0].prediction], [true, 8, 'none']);
});

test('extrapolation is exact integer arithmetic: rounded half up, clamped, holding beyond 60 s or over no time', () => {
  const next = random(9);
  const history = new PoseHistory();
  const entry = { avatar: 0, last: new Array(67).fill(0), before: new Array(67).fill(0) };
  for (let i = 0; i < 20000; ++i) {
    const limit = (k) => (k < 3 ? ROOT_LIMIT_MM : 1023);
    const big = next() < 0.5;
    entry.last = entry.last.map((_, k) => Math.round((next() * 2 - 1) * (big ? limit(k) : 5)));
    entry.before = entry.before.map((_, k) => Math.round((next() * 2 - 1) * (big ? limit(k) : 5)));
    history.time_ms = Math.floor(next() * 2 ** 32);
    const dt0 = [0, 1, 2, 3, 7, 100, 59999, 60000, 60001][Math.floor(next() * 9)];
    const dt1 = [0, 1, 2, 50, 99, 101, 60000, 60001, Math.floor(next() * 60001)][Math.floor(next() * 9)];
    history.before_time_ms = (history.time_ms - dt0) >>> 0;
    const got = history.predict(entry, 2, (history.time_ms + dt1) >>> 0);
    const want = entry.last.map((v, k) => {
      if (dt0 === 0 || dt0 > 60000 || dt1 > 60000) return v;
      const n = 2n * BigInt(v - entry.before[k]) * BigInt(dt1) + BigInt(dt0);
      const d = 2n * BigInt(dt0);
      const q = n >= 0n ? n / d : -((-n + d - 1n) / d);  // floor
      return Number(BigInt(Math.max(-limit(k), Math.min(limit(k), Number(BigInt(v) + q)))));
    });
    assert.deepEqual(got, want, `dt0 ${dt0} dt1 ${dt1}`);
  }
  assert.deepEqual(history.predict(entry, 1, 0), entry.last);
});

test('quantizePose: millimetres and 1/1023 rounded half away from zero, w >= 0 or the side of the held one', () => {
  const identity = Array.from({ length: PARTS }, () => [0, 0, 0, 1]);
  let q = quantizePose({ root_m: [0.0625, -0.0625, 1.5e-3], rotations: identity });
  assert.deepEqual(q.root_mm, [63, -63, 2]);  // 62.5 exactly (a float), -62.5; 1.5 mm as a float is 1.50000001
  assert.deepEqual(q.rotations[0], [0, 0, 0, 1023]);
  q = quantizePose({ root_m: [1e9, -1e9, Infinity], rotations: identity });
  assert.deepEqual(q.root_mm, [ROOT_LIMIT_MM, -ROOT_LIMIT_MM, 0]);
  q = quantizePose({ root_m: [NaN, 0, 0], rotations: [[0, 0, 0, 0], [NaN, 0, 0, 1], [0, 0, 0, -2], ...identity.slice(3)] });
  assert.deepEqual(q.root_mm, [0, 0, 0]);
  assert.deepEqual(q.rotations.slice(0, 3), [[0, 0, 0, 1023], [0, 0, 0, 1023], [0, 0, 0, 1023]]);
  assert.ok(!Object.is(quantizePose({ root_m: [-1e-7, 0, 0], rotations: identity }).root_mm[0], -0));
  const pose = walking(7, 1);
  const near = quantizePose(pose);
  for (const r of near.rotations) assert.ok(r[3] >= 0);
  const flipped = { ...pose, rotations: pose.rotations.map((r) => r.map((c) => -c)) };
  assert.deepEqual(quantizePose(flipped, near), near);
  for (const r of quantizePose(flipped).rotations) assert.ok(r[3] >= 0);
  const back = dequantizePose(near);
  for (const r of back.rotations) assert.ok(Math.abs(Math.hypot(...r) - 1) < 1e-6);
  assert.deepEqual(back.root_m, near.root_mm.map((mm) => Math.fround(mm / 1000)));
});

test('Exp-Golomb codes: v + 1 in binary after its length less one in zeros, at most 31 zeros', () => {
  const values = [0, 1, 2, 3, 6, 7, 8, 65535, 2 ** 31 - 1, 2 ** 31, 2 ** 32 - 2];
  const w = new BitWriter();
  for (const v of values) w.putUnsigned(v);
  for (const v of [0, -1, 1, -2, 1023, -1024, 2 ** 31 - 1, -(2 ** 31 - 1)]) w.putSigned(v);
  w.put(0x5, 3);
  w.flush();
  const r = new BitReader(Uint8Array.from(w.out), 0);
  for (const v of values) assert.equal(r.getUnsigned(), v);
  for (const v of [0, -1, 1, -2, 1023, -1024, 2 ** 31 - 1, -(2 ** 31 - 1)]) assert.equal(r.getSigned(), v);
  assert.equal(r.get(3), 5);
  assert.ok(r.atPaddedEnd());
  assert.deepEqual([0, 1, 2, 6, 7, 2 ** 32 - 2].map(BitWriter.unsignedBits), [1, 3, 3, 5, 7, 63]);
  assert.deepEqual([0, -1, 1, -2].map(BitWriter.signedBits), [1, 3, 3, 5]);
  // 0b0001000 0: 7 as ue; 32 zeros never end a code; a cut code is null.
  const one = new BitWriter();
  one.putUnsigned(7);
  one.flush();
  assert.deepEqual(one.out, [0b00010000]);
  assert.equal(new BitReader(Uint8Array.from([0, 0, 0, 0, 0x80, 0, 0, 0, 0]), 0).getUnsigned(), null);
  assert.equal(new BitReader(Uint8Array.from([0, 0, 0, 1, 0, 0, 0, 0]), 0).getUnsigned(), 2 ** 31 - 1);  // 31 zeros
  assert.equal(new BitReader(Uint8Array.from([0, 0x10]), 0).getUnsigned(), null);
});

test('the decoder takes any view of the bytes, refuses a frame above the limit first, never throws', () => {
  const frame = sequences[0].frames[0];
  const bytes = bytesOf(frame);
  const padded = new Uint8Array(bytes.length + 7);
  padded.set(bytes, 3);
  assert.deepEqual(new PoseStreamDecoder().decode(padded.subarray(3, 3 + bytes.length)).frame, frame.decoded);
  assert.deepEqual(new PoseStreamDecoder().decode(new DataView(padded.buffer, 3, bytes.length)).frame, frame.decoded);
  assert.deepEqual(new PoseStreamDecoder().decode(Uint8Array.from(bytes).buffer).frame, frame.decoded);
  const decoder = new PoseStreamDecoder();
  const result = decoder.decode(bytes, bytes.length - 1);
  assert.deepEqual([result.ok, result.error.code, result.error.field], [false, 'frame_too_large', '']);
  assert.equal(decoder.holds, false);
  assert.equal(decoder.decode(bytes, bytes.length).ok, true);
  assert.equal(decoder.holds, true);
});

test('the encoder refuses what is no frame: ids out of order or range, values beyond their ranges', () => {
  const rotations = Array.from({ length: PARTS }, () => [0, 0, 0, 1023]);
  const pose = { root_mm: [0, 0, 0], rotations };
  const encoder = new PoseStreamEncoder();
  assert.throws(() => encoder.encode(0, [{ avatar: 2, pose }, { avatar: 2, pose }]), RangeError);
  assert.throws(() => encoder.encode(0, [{ avatar: 65536, pose }]), RangeError);
  assert.throws(() => encoder.encode(0, [{ avatar: 1, pose: { ...pose, root_mm: [ROOT_LIMIT_MM + 1, 0, 0] } }]), RangeError);
  assert.throws(() => encoder.encode(0, [{ avatar: 1, pose: { ...pose, root_mm: [0.5, 0, 0] } }]), RangeError);
  assert.throws(() => encoder.encode(0, [{ avatar: 1, pose: { root_mm: [0, 0, 0], rotations: [[0, 0, 0, 1000], ...rotations.slice(1)] } }]), RangeError);
  // Nothing was written: the first frame is still seq 0.
  assert.equal(new PoseStreamDecoder().decode(encoder.encode(0, [{ avatar: 1, pose }])).frame.seq, 0);
});

// Seeded mutations of the vectors' frames (bits flipped, bytes cut, inserted, deleted, the
// header's varints changed), each in its place in its sequence: the decoder answers and never
// throws; a frame it refuses changes nothing held (the true frame then decodes to its meaning);
// a frame it takes is the one its meaning and the history write (every code in its one form).
test('random mutations of predicted pose frames never throw, and a refusal changes nothing held', () => {
  const next = random(13);
  const streams = sequences.filter((s) => s.encodes).map((s) => s.frames);
  let refused = 0;
  let taken = 0;
  for (let round = 0; round < 4000; ++round) {
    const frames = streams[Math.floor(next() * streams.length)];
    const at = Math.floor(next() * frames.length);
    const decoder = new PoseStreamDecoder();
    for (let i = 0; i < at; ++i) assert.equal(decoder.decode(bytesOf(frames[i])).ok, true);
    const bytes = [...bytesOf(frames[at])];
    for (let edits = 1 + Math.floor(next() * 2); edits > 0; --edits) {
      const where = Math.floor(next() * bytes.length);
      switch (Math.floor(next() * 5)) {
        case 0: bytes[where] ^= 1 << Math.floor(next() * 8); break;
        case 1: bytes.length = where; break;
        case 2: bytes.splice(where, 0, Math.floor(next() * 256)); break;
        case 3: bytes.splice(where, 1); break;
        default: bytes[Math.min(bytes.length - 1, 8 + Math.floor(next() * 3))] ^= 1 << Math.floor(next() * 8);
      }
    }
    const held = decoder.history;
    const mutated = Uint8Array.from(bytes);
    const result = decoder.decode(mutated);
    if (result.ok) {
      ++taken;
      assert.deepEqual(encodePoseStreamFrame(result.frame, held), mutated);
    } else {
      ++refused;
      assert.equal(typeof result.error.field, 'string');
      assert.notEqual(result.error.code, 'internal', result.error.message);
      assert.equal(decoder.history, held);
      const again = decoder.decode(bytesOf(frames[at]));
      assert.equal(again.ok, true, JSON.stringify(again.error));
      assert.deepEqual(again.frame, frames[at].decoded);
    }
  }
  assert.ok(refused > 2000 && taken > 100, `${refused} refused, ${taken} taken`);
});
