// Writes protocol/vectors/pose-stream.json: sequences of predicted pose frames (base64,
// protocol/README.md "Predicted poses (version 7)") with their meaning. One decoder takes each
// sequence's frames in order; a refused frame changes nothing it holds. The sequences of
// "encodes": true are written by the JS encoder from the motions below (each pose quantized on
// the side of the avatar's last held state) and an encoder fed their meanings (reset before
// each key frame but the first) writes the same bytes; the refused frames are put together bit
// by bit against what the decoder holds at that point, each named after the check it fails.
// Run: node protocol/js/tools/make-pose-stream-vectors.js
import { writeFileSync } from 'node:fs';
import { isDeepStrictEqual } from 'node:util';
import {
  BitWriter, PoseStreamDecoder, PoseStreamEncoder, ROOT_LIMIT_MM, quantizePose,
} from '../poseStreamCodec.js';
import { writeVarint } from '../varint.js';

const PARTS = 16;
const base64 = (bytes) => Buffer.from(bytes).toString('base64');
const check = (ok, what) => {
  if (!ok) throw new Error(what);
};

// ---- motions -------------------------------------------------------------------------------

const angleAxis = (angle, axis) => {
  const n = Math.hypot(...axis);
  const s = Math.sin(angle / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
};
// Hamilton product a * b of [x, y, z, w] quaternions.
const mul = (a, b) => [
  a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
];

/**
 * A walking figure (as tests/protocol/PoseStreamCodecTest.cpp's): the root at 1.4 m/s along a
 * slow curve from `x0` metres, every joint swinging about its own axis at the stride's
 * frequency by up to 40 degrees. t in seconds.
 */
function walking(avatar, t, x0 = 2 * (avatar % 8)) {
  const heading = 0.2 * t + avatar;
  const rotations = [angleAxis(heading, [0, 1, 0])];
  for (let p = 1; p < PARTS; ++p) {
    const swing = 0.7 * Math.sin(6.2 * t + 0.4 * p + avatar) / (1 + 0.1 * p);
    rotations.push(angleAxis(swing, [1, 0.3 * p, 0.1 * (p % 3)]));
  }
  return {
    avatar,
    root_m: [x0 + 1.4 * t * Math.sin(heading), 0.95 + 0.03 * Math.sin(6 * t), 1.4 * t * Math.cos(heading)],
    rotations,
  };
}
/** Standing still in a rest pose, arms a little down, facing `yaw`. */
function standing(avatar, root_m, yaw) {
  const rotations = [angleAxis(yaw, [0, 1, 0])];
  for (let p = 1; p < PARTS; ++p) rotations.push(angleAxis(0.05 * p, [p % 2 ? 1 : -1, 0.2, 0.5]));
  return { avatar, root_m, rotations };
}

// ---- the sequences the encoder writes ------------------------------------------------------

const sequences = [];

// Each step: {time_ms, avatars, reset?}; avatars are poses in metres and quaternions
// ({avatar, root_m, rotations}: the encoder quantizes them, as the server does) or, with
// `quantized`, [{avatar, pose: {root_mm, rotations}}] given to encode() as they are.
// `expect(frames)` checks that the meanings show what the name says.
function encoded(name, steps, expect) {
  const encoder = new PoseStreamEncoder();
  const decoder = new PoseStreamDecoder();
  const frames = [];
  for (const step of steps) {
    if (step.reset) encoder.reset();
    const bytes = step.quantized ? encoder.encode(step.time_ms, step.avatars)
      : encoder.encodeSnapshot({ time_ms: step.time_ms, avatars: step.avatars });
    const result = decoder.decode(bytes);
    check(result.ok, `${name}: ${JSON.stringify(result.error)}`);
    check(isDeepStrictEqual(result.frame, encoder.lastFrame), `${name}: decodes to another frame`);
    frames.push({ encoded: base64(bytes), valid: true, decoded: result.frame });
  }
  expect(frames.map((f) => f.decoded));
  // What the vectors promise: an encoder fed the meanings writes the same bytes.
  const again = new PoseStreamEncoder();
  frames.forEach((f, i) => {
    if (i > 0 && f.decoded.key) again.reset();
    const bytes = again.encode(f.decoded.time_ms, f.decoded.avatars.map((a) => ({ avatar: a.avatar, pose: a })));
    check(base64(bytes) === f.encoded, `${name}: frame ${i} does not re-encode to its bytes`);
  });
  sequences.push({ name, encodes: true, frames });
}

const predictions = (frame) => frame.avatars.map((a) => a.prediction);
const same = (a, b, what) => check(isDeepStrictEqual(a, b), `${what}: ${JSON.stringify(a)} is not ${JSON.stringify(b)}`);

encoded('a key frame of one avatar', [{ time_ms: 1000, avatars: [walking(7, 1)] }], (f) => {
  same(f[0].key, true, 'key');
  same(predictions(f[0]), ['none'], 'predictions');
});

encoded('avatars 0, 5, 300 and 65535 (ids with gaps) over four frames at 10 Hz: held after the key frame, '
  + 'then extrapolated (300 stands still: the tie goes to extrapolate), 5 stops and is held',
[0, 100, 200, 300].map((time_ms) => ({
  time_ms,
  avatars: [walking(0, time_ms / 1000), walking(5, Math.min(time_ms, 200) / 1000),
    standing(300, [-3, 0.93, 4], 2), walking(65535, time_ms / 1000)],
})), (f) => {
  same(f.map((x) => x.key), [true, false, false, false], 'keys');
  same(f[0].avatars.map((a) => a.avatar), [0, 5, 300, 65535], 'ids');
  same(predictions(f[0]), ['none', 'none', 'none', 'none'], 'frame 0');
  same(predictions(f[1]), ['hold', 'hold', 'hold', 'hold'], 'frame 1');
  same(predictions(f[2]), ['extrapolate', 'extrapolate', 'extrapolate', 'extrapolate'], 'frame 2');
  same(predictions(f[3]), ['extrapolate', 'hold', 'extrapolate', 'extrapolate'], 'frame 3');
});

encoded('avatar 9 appears (sent whole in a frame that is not key), 2 leaves and comes back whole, '
  + 'a frame of no avatars forgets them all',
[
  { time_ms: 500, avatars: [walking(1, 0.5), walking(2, 0.5)] },
  { time_ms: 550, avatars: [walking(1, 0.55), walking(2, 0.55), walking(9, 0.55)] },
  { time_ms: 600, avatars: [walking(1, 0.6), walking(9, 0.6)] },
  { time_ms: 650, avatars: [walking(1, 0.65), walking(2, 0.65), walking(9, 0.65)] },
  { time_ms: 700, avatars: [] },
  { time_ms: 750, avatars: [walking(1, 0.75)] },
], (f) => {
  same(f.map((x) => x.key), [true, false, false, false, false, false], 'keys');
  same(predictions(f[1]), ['hold', 'hold', 'none'], 'frame 1');
  same(predictions(f[2]), ['extrapolate', 'hold'], 'frame 2');
  same(predictions(f[3]), ['extrapolate', 'none', 'extrapolate'], 'frame 3');
  same(f[4].avatars, [], 'frame 4');
  same(predictions(f[5]), ['none'], 'frame 5');
});

{
  // Avatar 4 respawns 45 m away, every part turned 143° about z, at 300 ms: the record is sent whole, and its
  // history starts over there (held at 400 ms, extrapolated at 500).
  const respawned = (t) => {
    const p = walking(4, t);
    if (t < 0.3) return p;
    const turn = angleAxis(2.5, [0, 0, 1]);
    return { ...p, root_m: [p.root_m[0] + 27, p.root_m[1] + 1, p.root_m[2] - 36], rotations: p.rotations.map((r) => mul(turn, r)) };
  };
  encoded('a teleport: avatar 4 respawns 45 m away in another pose, "none" wins; its history starts over',
    [100, 200, 300, 400, 500].map((time_ms) => ({ time_ms, avatars: [walking(3, time_ms / 1000), respawned(time_ms / 1000)] })),
    (f) => {
      same(f.map(predictions), [['none', 'none'], ['hold', 'hold'], ['extrapolate', 'none'], ['extrapolate', 'hold'],
        ['extrapolate', 'extrapolate']], 'predictions');
    });
}

{
  // The pelvis turns about y through 180 degrees (w through 0): quantized on the side of the held
  // rotation, w goes negative rather than the sign flipping; at 300 ms the source gives every
  // quaternion negated (the same rotation), which costs nothing either.
  const turning = (time_ms) => {
    const p = standing(11, [1, 0.95, 2], Math.PI - 0.3 + 0.0015 * time_ms);
    return time_ms === 300 ? { ...p, rotations: p.rotations.map((r) => r.map((c) => -c)) } : p;
  };
  encoded('a rotation turning through w = 0, and one frame of the source\'s quaternions negated: each '
    + 'quantized on the side of the one held (w < 0 after the turn)',
  [0, 100, 200, 300, 400].map((time_ms) => ({ time_ms, avatars: [turning(time_ms)] })), (f) => {
    same(f.map(predictions), [['none'], ['hold'], ['extrapolate'], ['extrapolate'], ['extrapolate']], 'predictions');
    const w = f.map((x) => x.avatars[0].rotations[0][3]);
    check(w[0] > 0 && w[1] > 0 && w[3] < 0 && w[4] < 0, `pelvis w ${w}`);
    check(quantizePose(turning(400)).rotations[0][3] > 0, 'without a state held, w >= 0');
    const unflipped = standing(11, [1, 0.95, 2], Math.PI - 0.3 + 0.0015 * 300);
    same(quantizePose(turning(300), f[2].avatars[0]), quantizePose(unflipped, f[2].avatars[0]), 'q and -q near the held one');
  });
}

encoded('uneven frame spacing (100, 150, 30, 120 ms): extrapolated over dt1 other than dt0',
  [0, 100, 250, 280, 400].map((time_ms) => ({ time_ms, avatars: [walking(6, time_ms / 1000), walking(8, time_ms / 1000)] })),
  (f) => {
    same(f.slice(2).map(predictions), [['extrapolate', 'extrapolate'], ['extrapolate', 'extrapolate'], ['extrapolate', 'extrapolate']],
      'predictions');
  });

// Avatar 12 walks, waits from 1.1 s to 70 s, walks on.
const paused = (time_ms) => walking(12, (time_ms <= 1100 ? time_ms : time_ms - 68900) / 1000);
encoded('frames more than 60 s apart: extrapolation is holding (over a dt1 of 68.9 s, then a dt0 of '
  + '68.9 s: the tie goes to extrapolate), then extrapolates again',
[1000, 1100, 70000, 70100, 70200].map((time_ms) => ({ time_ms, avatars: [paused(time_ms)] })), (f) => {
  same(f.map(predictions), [['none'], ['hold'], ['extrapolate'], ['extrapolate'], ['extrapolate']], 'predictions');
  same([f[2].avatars[0].root_mm, f[2].avatars[0].rotations], [f[1].avatars[0].root_mm, f[1].avatars[0].rotations], 'paused');
});

encoded('the clock wraps past 2^32 - 1 ms: time differences are taken mod 2^32',
  [4294967100, 4294967200, 4, 104].map((time_ms) => ({
    time_ms,
    avatars: [walking(13, ((time_ms - 4294967100) >>> 0) / 1000)],
  })), (f) => {
    same(f.map(predictions), [['none'], ['hold'], ['extrapolate'], ['extrapolate']], 'predictions');
  });

encoded('a key frame mid-sequence (the encoder reset): every record whole again, seq goes on',
  [0, 50, 100, 150, 200, 250].map((time_ms) => ({
    time_ms,
    reset: time_ms === 150,
    avatars: [walking(20, time_ms / 1000), walking(21, time_ms / 1000)],
  })), (f) => {
    same(f.map((x) => x.key), [true, false, false, true, false, false], 'keys');
    same(f.map((x) => x.seq), [0, 1, 2, 3, 4, 5], 'seq');
    same(f.map(predictions), [['none', 'none'], ['hold', 'hold'], ['extrapolate', 'extrapolate'], ['none', 'none'],
      ['hold', 'hold'], ['extrapolate', 'extrapolate']], 'predictions');
  });

{
  // Integers given as they are: roots near ±(2^23 - 1) mm moving outward, so that extrapolation
  // is clamped; rotations with components of ±1023 and lengths at the ends of what is taken
  // (1021, and 1025 = |(0, 0, 64, 1023)|).
  const edges = [[0, 0, 0, 1023], [1023, 0, 0, 0], [0, -1023, 0, 0], [0, 0, -1023, 0], [0, 0, 0, -1023],
    [0, 0, 0, 1021], [0, 0, 64, 1023], [-1021, 0, 0, 0], [723, 0, 0, -723], [0, -591, 591, 591]];
  const rotations = Array.from({ length: PARTS }, (_, p) => edges[p % edges.length]);
  const L = ROOT_LIMIT_MM;
  const at = (root_mm) => ({ avatar: 40, pose: { root_mm, rotations } });
  const other = { avatar: 41, pose: { root_mm: [-L, L, -L], rotations: rotations.slice().reverse() } };
  encoded('values at the ends of their ranges: roots of ±(2^23 - 1) mm, rotation components of ±1023, '
    + 'lengths of 1021 and 1025; an extrapolation clamped to the range',
  [[L - 1000, -(L - 1000), 0], [L - 400, -(L - 400), 7], [L, -L, 14]].map((root_mm, i) => ({
    time_ms: 100 * i, quantized: true, avatars: [at(root_mm), other],
  })), (f) => {
    same(f.map(predictions), [['none', 'none'], ['hold', 'hold'], ['extrapolate', 'extrapolate']], 'predictions');
  });
}

{
  // Roots moving by 1, -1, 3 mm over 100 ms, extrapolated over 50 ms: 0.5, -0.5, 1.5 mm, which
  // round up (to 1, 0, 2); the poses are exactly the extrapolation, every residual 0.
  const rotations = Array.from({ length: PARTS }, () => [0, 0, 0, 1023]);
  const at = (root_mm) => [{ avatar: 2, pose: { root_mm, rotations } }];
  encoded('extrapolation rounds halves up: 0.5, -0.5 and 1.5 mm become 1, 0 and 2',
    [[0, [10, 10, 10]], [100, [11, 9, 13]], [150, [12, 9, 15]]].map(([time_ms, root_mm]) => ({
      time_ms, quantized: true, avatars: at(root_mm),
    })), (f) => {
      same(f.map(predictions), [['none'], ['hold'], ['extrapolate']], 'predictions');
    });
  // Every residual 0: after the header, a 3-bit id step, the prediction, 67 one-bit codes.
  const last = sequences[sequences.length - 1].frames[2];
  check(Buffer.from(last.encoded, 'base64').length === 10 + Math.ceil((3 + 2 + 67) / 8), 'every residual 0');
}

// ---- the refused frames --------------------------------------------------------------------

// A frame put together from its parts: the header's bytes (seq and count as numbers, or as
// bytes to write them wrong), then the records' bits: {step, prediction, whole: 67 integers}
// or {step, prediction, residuals: 67 integers}, or {bits(w)} writing what it likes; then
// `pad` as the padding bits, `extra` bytes after, and `cut`: the bytes kept (negative: dropped).
function frame({ magic = 0x46, kind = 1, format = 2, flags = 0, time_ms = 0, seq, count, records = [],
  pad = 0, extra = [], cut }) {
  const out = [magic, kind, format, flags];
  for (let i = 0; i < 4; ++i) out.push((time_ms >>> (8 * i)) & 0xff);
  const varint = (v) => (Array.isArray(v) ? out.push(...v) : writeVarint(out, v));
  varint(seq);
  varint(count ?? records.length);
  const w = new BitWriter(out);
  for (const r of records) {
    if (r.bits) {
      r.bits(w);
      continue;
    }
    w.putUnsigned(r.step);
    w.put(r.prediction, 2);
    if (r.whole) r.whole.forEach((v, k) => w.put(v, k < 3 ? 24 : 11));
    else r.residuals.forEach((v) => w.putSigned(v));
  }
  if (w.used > 0) w.put(pad, 8 - w.used);
  w.flush();
  out.push(...extra);
  const bytes = Uint8Array.from(out);
  return cut === undefined ? bytes : bytes.subarray(0, cut < 0 ? bytes.length + cut : cut);
}

const flat = (pose) => [...pose.root_mm, ...pose.rotations.flat()];
const zeros = () => new Array(3 + 4 * PARTS).fill(0);
const withValue = (values, k, v) => values.map((x, i) => (i === k ? v : x));
const rest = quantizePose(standing(0, [0.5, 0.95, -1.5], 0.3));
const pose2 = flat(quantizePose(walking(2, 1)));
const pose6 = flat(quantizePose(walking(6, 1)));

// One decoder's sequence of valid and refused frames.
class Refusals {
  constructor(name) {
    this.decoder = new PoseStreamDecoder();
    this.entry = { name, encodes: false, frames: [] };
    sequences.push(this.entry);
  }

  get history() {
    return this.decoder.history;
  }

  take(bytes, expect) {
    const result = this.decoder.decode(bytes);
    check(result.ok, `${this.entry.name}: a valid frame is refused: ${JSON.stringify(result.error)}`);
    expect?.(result.frame);
    this.entry.frames.push({ encoded: base64(bytes), valid: true, decoded: result.frame });
    return result.frame;
  }

  refuse(name, code, field, bytes) {
    const held = this.decoder.history;
    const result = this.decoder.decode(bytes);
    if (result.ok || result.error.code !== code || result.error.field !== field) {
      throw new Error(`${name}: expected ${code} at '${field}', got ${JSON.stringify(result.ok ? result.frame : result.error)}`);
    }
    check(this.decoder.history === held, `${name}: the refusal changed what is held`);
    this.entry.frames.push({ name, encoded: base64(bytes), valid: false, error: { code, field } });
  }
}

// The residuals that make `values` of a record predicted `prediction` (1 hold, 2 extrapolate)
// for the avatar at time_ms, against what the decoder holds.
const residualsOf = (history, avatar, prediction, time_ms, values) => {
  const predicted = history.predict(history.find(avatar), prediction, time_ms);
  return values.map((v, k) => v - predicted[k]);
};

{
  const s = new Refusals('refused headers, between a key frame and the frame that follows it');
  const key = { flags: 1, time_ms: 1000, seq: 0, records: [{ step: 4, prediction: 0, whole: pose2 }] };
  const next = { time_ms: 1050, seq: 1, records: [{ step: 4, prediction: 1, residuals: zeros() }] };
  s.take(frame(key));
  s.refuse('shorter than the header and two varints (9 bytes)', 'bad_binary', '', frame({ ...next, records: [], cut: 9 }));
  s.refuse('another magic', 'bad_binary', '/magic', frame({ ...next, magic: 0x47 }));
  s.refuse("a rocket events frame's kind (3)", 'bad_binary', '/kind', frame({ ...next, kind: 3 }));
  s.refuse('format 1 (sampled poses)', 'unsupported_version', '/version', frame({ ...next, format: 1 }));
  s.refuse('format 3', 'unsupported_version', '/version', frame({ ...next, format: 3 }));
  s.refuse('flags bit 1 set', 'bad_value', '/flags', frame({ ...next, flags: 2 }));
  s.refuse('flags of a key frame with bit 7 set', 'bad_value', '/flags', frame({ ...key, flags: 0x81 }));
  s.refuse('seq cut short', 'bad_binary', '/seq', frame({ ...next, seq: [0x81, 0x80], count: [], records: [] }));
  s.refuse('seq longer than needed', 'bad_binary', '/seq', frame({ ...next, seq: [0x81, 0x00] }));
  s.refuse('seq above 32 bits', 'bad_binary', '/seq', frame({ ...next, seq: [0xff, 0xff, 0xff, 0xff, 0x1f] }));
  s.refuse('the avatar count cut short', 'bad_binary', '/avatars', frame({ ...next, count: [0x81], records: [] }));
  s.refuse('the avatar count longer than needed', 'bad_binary', '/avatars', frame({ ...next, count: [0x81, 0x00] }));
  s.refuse('65537 avatars', 'out_of_range', '/avatars', frame({ ...next, count: 65537 }));
  s.refuse('65536 avatars (the most) claimed, one there: cut short at the second id', 'bad_binary',
    '/avatars/1/avatar', frame({ ...next, count: 65536 }));
  s.take(frame(next), (f) => same(predictions(f), ['hold'], 'the frame after'));
}

{
  const s = new Refusals('refused references: a frame that is not key with nothing held, a gap in seq, '
    + 'a seq repeated; each changes nothing held');
  const at = (seq) => ({ time_ms: 2000 + 100 * seq, seq, records: [{ step: 6, prediction: seq > 1 ? 2 : 1, residuals: zeros() }] });
  s.refuse('a frame that is not key to a decoder holding nothing', 'bad_reference', '/seq', frame(at(1)));
  s.take(frame({ flags: 1, time_ms: 2000, seq: 0, records: [{ step: 6, prediction: 0, whole: pose6 }] }));
  s.take(frame(at(1)));
  s.refuse('seq 3 after 1 (a frame missed)', 'bad_reference', '/seq', frame(at(3)));
  s.refuse('seq 1 again', 'bad_reference', '/seq', frame(at(1)));
  s.refuse('seq 0 after 1', 'bad_reference', '/seq', frame(at(0)));
  s.take(frame(at(2)), (f) => same(predictions(f), ['extrapolate'], 'the frame after'));
  s.refuse('seq 2 again, even with nothing but a count of 0', 'bad_reference', '/seq', frame({ time_ms: 2300, seq: 2 }));
}

{
  const s = new Refusals('refused predictions without the state they need');
  // Avatars 1 and 4 held from a key frame: neither has a state before it yet.
  const key = { flags: 1, time_ms: 100, seq: 0, records: [{ step: 1, prediction: 0, whole: flat(rest) }, { step: 2, prediction: 0, whole: pose2 }] };
  s.take(frame(key));
  s.refuse('hold for avatar 2, not held', 'bad_reference', '/avatars/1/prediction', frame({
    time_ms: 150, seq: 1, records: [{ step: 1, prediction: 1, residuals: zeros() }, { step: 0, prediction: 1, residuals: zeros() }],
  }));
  s.refuse('hold for avatar 5, after the last held', 'bad_reference', '/avatars/2/prediction', frame({
    time_ms: 150, seq: 1,
    records: [{ step: 1, prediction: 1, residuals: zeros() }, { step: 2, prediction: 1, residuals: zeros() },
      { step: 0, prediction: 1, residuals: zeros() }],
  }));
  s.refuse('extrapolate for avatar 1, held from a key frame only (no state before)', 'bad_reference', '/avatars/0/prediction',
    frame({ time_ms: 150, seq: 1, records: [{ step: 1, prediction: 2, residuals: zeros() }] }));
  s.refuse('a key frame with a hold record: a key frame starts from nothing', 'bad_reference', '/avatars/0/prediction',
    frame({ flags: 1, time_ms: 150, seq: 1, records: [{ step: 1, prediction: 1, residuals: zeros() }] }));
  // Avatar 1 held, avatar 7 appears whole.
  s.take(frame({ time_ms: 150, seq: 1, records: [{ step: 1, prediction: 1, residuals: zeros() }, { step: 5, prediction: 0, whole: pose6 }] }),
    (f) => same(predictions(f), ['hold', 'none'], 'seq 1'));
  s.refuse('extrapolate for avatar 7, which came whole in the frame before', 'bad_reference', '/avatars/1/prediction',
    frame({ time_ms: 200, seq: 2, records: [{ step: 1, prediction: 2, residuals: zeros() }, { step: 5, prediction: 2, residuals: zeros() }] }));
  s.refuse('hold for avatar 4, which the frame before left out (forgotten)', 'bad_reference', '/avatars/1/prediction',
    frame({ time_ms: 200, seq: 2, records: [{ step: 1, prediction: 2, residuals: zeros() }, { step: 2, prediction: 1, residuals: zeros() }] }));
  s.take(frame({ time_ms: 200, seq: 2, records: [{ step: 1, prediction: 2, residuals: zeros() }, { step: 5, prediction: 1, residuals: zeros() }] }),
    (f) => same(predictions(f), ['extrapolate', 'hold'], 'seq 2'));
}

{
  const s = new Refusals('refused records: ids, predictions, values cut short or out of range, rotations not of '
    + 'unit length, padding and trailing bytes; then the frame that follows');
  // Avatars 2 and 6, then held: at seq 2 both have a state before.
  s.take(frame({ flags: 1, time_ms: 3000, seq: 0, records: [{ step: 2, prediction: 0, whole: pose2 }, { step: 3, prediction: 0, whole: pose6 }] }));
  s.take(frame({ time_ms: 3100, seq: 1, records: [{ step: 2, prediction: 1, residuals: zeros() }, { step: 3, prediction: 1, residuals: zeros() }] }));
  const T = 3200;
  const next = (records, over = {}) => frame({ time_ms: T, seq: 2, records, ...over });
  const hold = (step, residuals = zeros()) => ({ step, prediction: 1, residuals });
  const key = (records, over = {}) => frame({ flags: 1, time_ms: T, seq: 2, records, ...over });
  const good = [hold(2), hold(3)];

  // Ids.
  s.refuse('a third id step cut short (the count says 3)', 'bad_binary', '/avatars/2/avatar', next(good, { count: 3 }));
  s.refuse('an id step of 32 leading zeros', 'bad_binary', '/avatars/0/avatar',
    next([{ bits: (w) => { w.put(0, 32); w.put(1, 1); w.put(1, 32); w.put(1, 2); zeros().forEach((v) => w.putSigned(v)); } }]));
  s.refuse('an id step of 2^32 - 2 (31 leading zeros, the longest code): above 65535', 'out_of_range', '/avatars/0/avatar',
    next([hold(2 ** 32 - 2)]));
  s.refuse('a first id of 65536', 'out_of_range', '/avatars/0/avatar', key([{ step: 65536, prediction: 0, whole: pose2 }]));
  s.refuse('an id of 65536 by its step after 65535', 'out_of_range', '/avatars/1/avatar',
    key([{ step: 65535, prediction: 0, whole: pose2 }, { step: 0, prediction: 0, whole: pose2 }]));

  // Predictions.
  s.refuse('prediction 3', 'bad_value', '/avatars/1/prediction', next([hold(2), { step: 3, prediction: 3, residuals: zeros() }]));
  s.refuse('the prediction cut short (one bit of it left)', 'bad_binary', '/avatars/0/prediction',
    key([{ bits: (w) => w.putUnsigned(7) }], { count: 1 }));

  // Values cut short.
  s.refuse('whole values cut short in the root', 'bad_binary', '/avatars/0/root_mm', key([{ step: 2, prediction: 0, whole: pose2 }], { cut: 14 }));
  s.refuse('whole values cut short in the last rotation', 'bad_binary', '/avatars/1/rotations/15',
    key([{ step: 2, prediction: 0, whole: pose2 }, { step: 3, prediction: 0, whole: pose6 }], { cut: -1 }));
  s.refuse('residuals cut short in the last rotation', 'bad_binary', '/avatars/1/rotations/15', next(good, { cut: -1 }));
  s.refuse('a residual of 32 leading zeros', 'bad_binary', '/avatars/0/root_mm',
    next([{ bits: (w) => { w.putUnsigned(2); w.put(1, 2); w.put(0, 32); w.put(1, 1); w.put(0, 32); } }, hold(3)]));

  // Values out of range.
  const held2 = s.history.find(2);
  const held6 = s.history.find(6);
  const moved = (entry, prediction, k, v) => residualsOf(s.history, entry.avatar, prediction, T, withValue(entry.last, k, v));
  s.refuse('a root of 2^23 mm (the one held + its residual)', 'out_of_range', '/avatars/0/root_mm',
    next([hold(2, moved(held2, 1, 1, 2 ** 23)), hold(3)]));
  s.refuse('a root of -2^23 mm, extrapolated', 'out_of_range', '/avatars/1/root_mm',
    next([hold(2), { step: 3, prediction: 2, residuals: moved(held6, 2, 2, -(2 ** 23)) }]));
  s.refuse('a residual of 2^31 - 1 (31 leading zeros, the largest) on a root', 'out_of_range', '/avatars/0/root_mm',
    next([hold(2, withValue(zeros(), 0, 2 ** 31 - 1)), hold(3)]));
  s.refuse('a rotation component of 1024 (held + its residual), before a record cut short', 'out_of_range', '/avatars/1/rotations/5',
    next([hold(2), hold(3, moved(held6, 1, 3 + 4 * 5 + 2, 1024))], { cut: -1 }));
  s.refuse('a root of -2^23 mm sent whole (24 bits hold it; the range does not)', 'out_of_range', '/avatars/0/root_mm',
    key([{ step: 2, prediction: 0, whole: withValue(pose2, 1, -(2 ** 23)) }]));
  s.refuse('a rotation component of -1024 sent whole', 'out_of_range', '/avatars/0/rotations/15',
    key([{ step: 2, prediction: 0, whole: withValue(pose2, 3 + 4 * 15, -1024) }]));

  // Rotations not of unit length (squared length outside 1021²..1025²).
  s.refuse('a rotation of length 1020, sent whole', 'out_of_range', '/avatars/0/rotations/0',
    key([{ step: 2, prediction: 0, whole: [0, 0, 0, 0, 0, 0, 1020, ...flat(rest).slice(7)] }]));
  s.refuse('a rotation (0, 0, 65, 1023), sent whole: longer than 1025', 'out_of_range', '/avatars/1/rotations/9',
    key([{ step: 2, prediction: 0, whole: pose2 }, { step: 3, prediction: 0, whole: [...pose6.slice(0, 39), 0, 0, 65, 1023, ...pose6.slice(43)] }]));
  s.refuse('a held rotation made (0, 0, 0, 0) by its residuals', 'out_of_range', '/avatars/1/rotations/3',
    next([hold(2), hold(3, residualsOf(s.history, 6, 1, T, [...held6.last.slice(0, 15), 0, 0, 0, 0, ...held6.last.slice(19)]))]));
  s.refuse('a rotation of length 0 in a whole record cut short: cut short is found first', 'bad_binary', '/avatars/0/rotations/15',
    key([{ step: 2, prediction: 0, whole: [...pose2.slice(0, 3), 0, 0, 0, 0, ...pose2.slice(7)] }], { cut: -1 }));

  // The end of the frame.
  s.refuse('a padding bit set', 'bad_binary', '/avatars', next(good, { pad: 1 }));
  s.refuse('a byte after the padding', 'bad_binary', '/avatars', next(good, { extra: [0] }));
  s.refuse('a byte after a count of 0', 'bad_binary', '/avatars', next([], { extra: [0] }));
  s.refuse('a key frame refused (a byte after it) keeps what is held', 'bad_binary', '/avatars',
    key([{ step: 5, prediction: 0, whole: pose6 }], { extra: [0x80] }));
  s.take(next(good), (f) => same(predictions(f), ['hold', 'hold'], 'the frame after'));
}

// Checks that the refused frames' padding and cuts hit what they name (a frame that ends on a
// byte boundary has no padding to set).
for (const sequence of sequences) {
  for (const f of sequence.frames) {
    if (f.name === 'a padding bit set') check(Buffer.from(f.encoded, 'base64').at(-1) & 1, 'no padding bit');
  }
}

// ---- the file ------------------------------------------------------------------------------

// JSON with an avatar record (and any short array or object) on one line.
function format(value, indent = '') {
  const line = JSON.stringify(value);
  if (typeof value !== 'object' || value === null || line.length <= 80 || Object.hasOwn(value, 'root_mm')) return line;
  const inner = `${indent}  `;
  if (Array.isArray(value)) return `[\n${value.map((v) => inner + format(v, inner)).join(',\n')}\n${indent}]`;
  return `{\n${Object.entries(value).map(([k, v]) => `${inner}${JSON.stringify(k)}: ${format(v, inner)}`).join(',\n')}\n${indent}}`;
}

writeFileSync(new URL('../../vectors/pose-stream.json', import.meta.url), `${format(sequences)}\n`);
const frames = sequences.flatMap((s) => s.frames);
console.log(`${sequences.length} sequences (${sequences.filter((s) => s.encodes).length} encoded), ${frames.length} frames: `
  + `${frames.filter((f) => f.valid).length} valid, ${frames.filter((f) => !f.valid).length} refused`);
