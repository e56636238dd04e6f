// The JS pose evaluator (src/motion.js) against the shared pose vectors written from the C++
// (protocol/vectors/segment-poses.json), plus properties that follow from the C++ definitions.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import {
  MotionLibrary, MotionLibraryError, SegmentTrack, POSE_STRIDE, composePlacement, createPose,
  forwardKinematics, groundOf, placePose,
  sampleClip, segmentPose, wrapAngle,
} from '../../src/motion.js';
import { PART_COUNT, STANDARD_SKELETON } from '../../src/skeleton.js';
import { decodeServerMessage, encode } from '../../../protocol/js/codec.js';

const repo = fileURLToPath(new URL('../../../', import.meta.url));
const vectorsPath = `${repo}protocol/vectors/segment-poses.json`;
const libraryPath = `${repo}scenarios/motions/default.json`;
const library = new MotionLibrary(JSON.parse(readFileSync(libraryPath, 'utf8')), 'default.json');

const positions = new Float64Array(3 * PART_COUNT);
const rotations = new Float64Array(4 * PART_COUNT);
const pose = createPose();

// Angle (radians) between two rotations given as quaternions of either sign, normalised first;
// 4 atan2(|a - b|, |a + b|) stays accurate for tiny angles, where 2 acos(a . b) does not.
const quatAngle = (a, b) => {
  const na = Math.hypot(a[0], a[1], a[2], a[3]);
  const nb = Math.hypot(b[0], b[1], b[2], b[3]);
  const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let diff = 0;
  let sum = 0;
  for (let i = 0; i < 4; ++i) {
    diff += (a[i] / na - (sign * b[i]) / nb) ** 2;
    sum += (a[i] / na + (sign * b[i]) / nb) ** 2;
  }
  return 4 * Math.atan2(Math.sqrt(diff), Math.sqrt(sum));
};

test('pose vectors: every case within the stated tolerance of the C++ evaluation', (t) => {
  if (!existsSync(vectorsPath)) {
    t.skip('protocol/vectors/segment-poses.json is absent');
    return;
  }
  const doc = JSON.parse(readFileSync(vectorsPath, 'utf8'));
  assert.equal(doc.format, 'feint-pose-vectors');
  const lib = doc.library && doc.library !== 'scenarios/motions/default.json'
    ? new MotionLibrary(JSON.parse(readFileSync(`${repo}${doc.library}`, 'utf8')), doc.library)
    : library;
  const tolPos = doc.tolerance?.position_m ?? 1e-4;
  const tolRot = doc.tolerance?.rotation ?? 1e-4;
  assert.ok(doc.cases.length > 0);
  for (const c of doc.cases) {
    const track = new SegmentTrack();
    for (const s of c.segments) track.add(s.clip, s.start_time_s, s.x, s.z, s.yaw, s.blend_frames);
    assert.equal(track.poseAt(lib, c.time_s, pose), true, c.name);
    forwardKinematics(pose, positions, rotations);
    assert.equal(c.parts.length, PART_COUNT, c.name);
    c.parts.forEach((part, i) => {
      for (let k = 0; k < 3; ++k) {
        const d = Math.abs(positions[3 * i + k] - part.position[k]);
        assert.ok(d <= tolPos, `${c.name}: part ${i} position[${k}] off by ${d} m`);
      }
      const [w, x, y, z] = part.rotation;
      const angle = quatAngle([x, y, z, w], rotations.subarray(4 * i, 4 * i + 4));
      assert.ok(angle <= tolRot, `${c.name}: part ${i} rotation off by ${angle} rad`);
    });
  }
});

test('the rest pose stands at the skeleton\'s documented joint heights', () => {
  const rest = createPose();
  rest[1] = 0.95;
  forwardKinematics(rest, positions, rotations);
  const height = (i) => positions[3 * i + 1];
  assert.ok(Math.abs(height(1) - 1.05) < 1e-9);  // spine
  assert.ok(Math.abs(height(2) - 1.25) < 1e-9);  // chest
  assert.ok(Math.abs(height(3) - 1.5) < 1e-9);   // neck base
  assert.ok(Math.abs(height(4) - 1.45) < 1e-9);  // left shoulder
  assert.ok(Math.abs(positions[3 * 4] - 0.2) < 1e-9);  // the figure's left is +X
  assert.ok(Math.abs(height(11) - 0.47) < 1e-9); // knee
  assert.ok(Math.abs(height(12) - 0.07) < 1e-9); // ankle
  assert.equal(STANDARD_SKELETON.length, PART_COUNT);
});

test('every clip starts at the identity placement, inverse clips included', () => {
  const ground = [0, 0, 0];
  for (const clip of library.clips.values()) {
    groundOf(clip.frames[0], ground);
    assert.ok(Math.hypot(ground[0], ground[1]) < 1e-5, `clip ${clip.id} frame 0 off the origin`);
    assert.ok(Math.abs(ground[2]) < 1e-4, `clip ${clip.id} frame 0 turned by ${ground[2]}`);
  }
});

test('an inverse clip is its source backwards: placed at the source\'s last ground, frames match', () => {
  const inverse = library.clips.get(16);  // Inverse of Walk_forward1
  const source = library.clips.get(2);
  assert.equal(inverse.frameCount, source.frameCount);
  const last = groundOf(source.frames[source.frameCount - 1], [0, 0, 0]);
  const placed = createPose();
  for (let k = 0; k < inverse.frameCount; ++k) {
    placePose(last[0], last[1], last[2], inverse.frames[k], placed);
    const original = source.frames[source.frameCount - 1 - k];
    for (let i = 0; i < 3; ++i) assert.ok(Math.abs(placed[i] - original[i]) < 1e-5);
    assert.ok(quatAngle(placed.subarray(3, 7), original.subarray(3, 7)) < 1e-4);
  }
});

test('sampleClip clamps outside the clip and interpolates between frames', () => {
  const clip = library.clips.get(2);
  const out = createPose();
  sampleClip(clip, -3, out);
  assert.deepEqual(Array.from(out), Array.from(clip.frames[0]));
  sampleClip(clip, 1e6, out);
  assert.deepEqual(Array.from(out), Array.from(clip.frames[clip.frameCount - 1]));
  sampleClip(clip, 2.5, out);
  for (let i = 0; i < 3; ++i) {
    assert.ok(Math.abs(out[i] - (clip.frames[2][i] + clip.frames[3][i]) / 2) < 1e-9);
  }
});

test('a segment stream is continuous across a transition and blends over the overlap', () => {
  // Walk forward 1 then walk sideway left from where the first's blend window opens.
  const first = { clip: 2, start_time_s: 10, x_m: 1, z_m: -2, yaw_rad: 0.7 };
  const c2 = library.clips.get(2);
  const s = c2.successor;
  const next = {
    clip: 19,
    start_time_s: 10 + library.advanceSeconds(2),
    x_m: 1 + Math.cos(0.7) * s[0] + Math.sin(0.7) * s[1],
    z_m: -2 - Math.sin(0.7) * s[0] + Math.cos(0.7) * s[1],
    yaw_rad: wrapAngle(0.7 + s[2]),
  };
  const before = createPose();
  const after = createPose();
  segmentPose(library, next, first, next.start_time_s - 1e-6, before);
  segmentPose(library, next, first, next.start_time_s + 1e-6, after);
  for (let i = 0; i < POSE_STRIDE; ++i) assert.ok(Math.abs(before[i] - after[i]) < 1e-3, `component ${i}`);
  // Past the overlap the previous clip no longer counts.
  const late = createPose();
  const alone = createPose();
  const t = next.start_time_s + (library.blendFrames + 1) / library.fps;
  segmentPose(library, next, first, t, late);
  segmentPose(library, next, null, t, alone);
  assert.deepEqual(Array.from(late), Array.from(alone));
  // Inside it, the blend differs from either clip alone.
  const mid = next.start_time_s + library.blendFrames / 2 / library.fps;
  segmentPose(library, next, first, mid, late);
  segmentPose(library, next, null, mid, alone);
  let largest = 0;
  for (let i = 0; i < POSE_STRIDE; ++i) largest = Math.max(largest, Math.abs(late[i] - alone[i]));
  assert.ok(largest > 1e-3, `the blend changed nothing (${largest})`);
});

test('a segment track keeps segments ordered and evaluates the one playing', () => {
  const track = new SegmentTrack();
  track.add(2, 1.0, 5, 0, 0);
  track.add(3, 2.0, 0, 0, 0);
  track.add(13, 3.0, 9, 0, 0);
  assert.equal(track.size, 3);
  assert.equal(track.current(0.5).clip, 2);
  assert.equal(track.current(2.5).clip, 3);
  assert.equal(track.current(99).clip, 13);
  track.add(4, 3.0, 9, 0, 0);  // same start: replaces
  assert.equal(track.size, 3);
  assert.equal(track.current(3.1).clip, 4);
  track.add(5, 2.0005, 9, 0, 0);  // no later than queued ones (within 2 ms): replaces them all
  assert.equal(track.size, 2);
  assert.equal(track.current(3.1).clip, 5);
  track.add(4, 3.0, 9, 0, 0);
  track.prune(3.5);
  assert.equal(track.size, 2);
  assert.equal(track.current(3.5).clip, 4);
  for (let k = 0; k < 20; ++k) track.add(13, 10 + k, 0, 0, 0);
  assert.equal(track.size, 8);
  assert.equal(track.current(1e9).start_time_s, 29);
});

// The default library with clip 1 going on with clip 2 and clip 2 with clip 3 (each one of
// its `next`), as the pieces of a motion graph do.
const goesOnDoc = () => {
  const doc = JSON.parse(readFileSync(libraryPath, 'utf8'));
  const byId = new Map(doc.clips.map((c) => [c.id, c]));
  let chain = null;
  for (const c of doc.clips) {
    const n = c.next.find((id) => id !== c.id && byId.get(id).next.some((m) => m !== id && m !== c.id));
    if (n !== undefined) {
      chain = [c.id, n, byId.get(n).next.find((m) => m !== n && m !== c.id)];
      break;
    }
  }
  byId.get(chain[0]).goes_on = chain[1];
  byId.get(chain[1]).goes_on = chain[2];
  return { doc, chain };
};

test('a track plays the clips that go on though their segments were left out', () => {
  const { doc, chain } = goesOnDoc();
  const lib = new MotionLibrary(doc, 'goes-on');
  const [a, b, c] = chain;
  assert.equal(lib.clips.get(a).goesOn, b);
  // The full stream, built as the server appends: each at its predecessor's successor.
  const full = [{ clip: a, start_time_s: 1.0, x_m: 1, z_m: 2, yaw_rad: 0.5 }];
  for (const next of [b, c]) {
    const p = full[full.length - 1];
    const at = composePlacement(p.x_m, p.z_m, p.yaw_rad, lib.clips.get(p.clip).successor, [0, 0, 0]);
    full.push({ clip: next, start_time_s: p.start_time_s + lib.advanceSeconds(p.clip), x_m: at[0], z_m: at[1], yaw_rad: at[2] });
  }
  const explicit = new SegmentTrack();
  for (const s of full) explicit.add(s.clip, s.start_time_s, s.x_m, s.z_m, s.yaw_rad);
  const implicit = new SegmentTrack();
  implicit.add(a, 1.0, 1, 2, 0.5);
  assert.equal(implicit.size, 1);
  const want = createPose();
  const end = full[2].start_time_s + lib.advanceSeconds(c) + 0.5;
  for (let t = 1.0; t < end; t += 0.013) {
    assert.equal(explicit.poseAt(lib, t, want), true);
    assert.equal(implicit.poseAt(lib, t, pose), true);
    for (let i = 0; i < 3; ++i) assert.ok(Math.abs(pose[i] - want[i]) < 1e-9, `t ${t}: root[${i}]`);
  }
  assert.equal(implicit.size, 3, 'the clip that does not go on ends the implicit ones');
  for (let i = 0; i < 3; ++i) {
    assert.equal(implicit.segment(i).clip, full[i].clip);
    assert.ok(Math.abs(implicit.segment(i).start_time_s - full[i].start_time_s) < 1e-12);
  }
  // A segment that arrives replaces the implicit ones at or after its start.
  const replan = new SegmentTrack();
  replan.add(a, 1.0, 1, 2, 0.5);
  replan.poseAt(lib, full[2].start_time_s + 0.01, pose);
  assert.equal(replan.size, 3);
  replan.add(13, full[1].start_time_s + 0.0004, 7, 7, 0);
  assert.equal(replan.size, 2);
  assert.equal(replan.segment(1).clip, 13);
  // One that arrives after left-out ones: they are filled in before it when time comes.
  const gap = new SegmentTrack();
  gap.add(a, 1.0, 1, 2, 0.5);
  gap.add(c, full[2].start_time_s, full[2].x_m, full[2].z_m, full[2].yaw_rad);
  assert.equal(gap.size, 2);
  gap.poseAt(lib, full[1].start_time_s + 0.05, pose);
  assert.equal(gap.size, 3);
  assert.equal(gap.segment(1).clip, b);
  explicit.poseAt(lib, full[1].start_time_s + 0.05, want);
  for (let i = 0; i < 3; ++i) assert.ok(Math.abs(pose[i] - want[i]) < 1e-9);
});

test('a library clip whose goes_on is not one of its next is refused, naming the field', () => {
  const doc = JSON.parse(readFileSync(libraryPath, 'utf8'));
  const clip = doc.clips[0];
  clip.goes_on = doc.clips.map((c) => c.id).find((id) => !clip.next.includes(id));
  assert.throws(() => new MotionLibrary(doc, 'bad'), (err) => err instanceof MotionLibraryError && /field 'goes_on'/.test(err.message));
});

test('wrapAngle wraps to (-pi, pi]', () => {
  assert.ok(Math.abs(wrapAngle(Math.PI) - Math.PI) < 1e-12);
  assert.ok(Math.abs(wrapAngle(-Math.PI) - Math.PI) < 1e-12);
  assert.ok(Math.abs(wrapAngle(3 * Math.PI / 2) + Math.PI / 2) < 1e-12);
  assert.ok(Math.abs(wrapAngle(0.25)) - 0.25 < 1e-12);
});

test('a library document with a bad clip is refused with the clip and field named', () => {
  const doc = JSON.parse(readFileSync(libraryPath, 'utf8'));
  doc.clips[1].poses[3] = doc.clips[1].poses[3].slice(0, 10);
  assert.throws(() => new MotionLibrary(doc, 'bad.json'),
    /bad\.json: clip 2 \(Walk forward 1\), field 'poses\[3\]'/);
});

test('segmentPose: a clip going on (its predecessor names it in goes_on) is not blended', () => {
  const doc = JSON.parse(readFileSync(libraryPath, 'utf8'));
  // Clip 2 names clip 3, one of its successors, as the one going on with it.
  doc.clips[1].goes_on = 3;
  const goingOn = new MotionLibrary(doc, 'default.json with goes_on');
  const first = { clip: 2, start_time_s: 10, x_m: 1, z_m: -2, yaw_rad: 0.7 };
  const s = goingOn.clips.get(2).successor;
  const next = {
    clip: 3,
    start_time_s: 10 + goingOn.advanceSeconds(2),
    x_m: 1 + Math.cos(0.7) * s[0] + Math.sin(0.7) * s[1],
    z_m: -2 - Math.sin(0.7) * s[0] + Math.cos(0.7) * s[1],
    yaw_rad: wrapAngle(0.7 + s[2]),
  };
  const mid = next.start_time_s + goingOn.blendFrames / 2 / goingOn.fps;
  const withPrevious = createPose();
  const alone = createPose();
  segmentPose(goingOn, next, first, mid, withPrevious);
  segmentPose(goingOn, next, null, mid, alone);
  assert.deepEqual(Array.from(withPrevious), Array.from(alone));
  // Without goes_on the same pair blends.
  segmentPose(library, next, first, mid, withPrevious);
  assert.notDeepEqual(Array.from(withPrevious), Array.from(alone));
  doc.clips[1].goes_on = 13;  // not one of clip 2's next
  assert.throws(() => new MotionLibrary(doc, 'bad'), /goes_on/);
});

test('implicit-segment vectors: the track holds what the bot\'s mirror holds (shared with the C++)', () => {
  const doc = JSON.parse(readFileSync(`${repo}protocol/vectors/implicit-segments.json`, 'utf8'));
  assert.equal(doc.format, 'feint-implicit-segment-vectors');
  const libDoc = JSON.parse(readFileSync(`${repo}${doc.library}`, 'utf8'));
  for (const c of libDoc.clips) if (doc.goes_on[c.id] !== undefined) c.goes_on = doc.goes_on[c.id];
  const lib = new MotionLibrary(libDoc, 'implicit vectors');
  assert.ok(doc.cases.length >= 5);
  for (const c of doc.cases) {
    const track = new SegmentTrack();
    for (const s of c.steps) {
      if (s.add) track.add(s.add[0], s.add[1], s.add[2], s.add[3], s.add[4]);
      else track.extend(lib, s.extend);
    }
    assert.equal(track.size, c.held.length, c.name);
    c.held.forEach((want, i) => {
      const g = track.segment(i);
      assert.equal(g.clip, want[0], `${c.name}: segment ${i} clip`);
      assert.ok(Math.abs(g.start_time_s - want[1]) <= doc.tolerance.start_s, `${c.name}: segment ${i} start`);
      assert.ok(Math.abs(g.x_m - want[2]) <= doc.tolerance.position_m, `${c.name}: segment ${i} x`);
      assert.ok(Math.abs(g.z_m - want[3]) <= doc.tolerance.position_m, `${c.name}: segment ${i} z`);
      assert.ok(Math.abs(g.yaw_rad - want[4]) <= doc.tolerance.yaw_rad, `${c.name}: segment ${i} yaw`);
    });
  }
});

// A held segment's fields, to compare tracks record by record.
const held = (track) => Array.from({ length: track.size }, (_, i) => ({ ...track.segment(i) }));

// The segment the server appends after `p` with clip `next` (World::appendSegment).
const appended = (lib, p, next) => {
  const at = composePlacement(p.x_m, p.z_m, p.yaw_rad, lib.clips.get(p.clip).successor, [0, 0, 0]);
  return { clip: next, start_time_s: p.start_time_s + lib.advanceSeconds(p.clip), x_m: at[0], z_m: at[1], yaw_rad: at[2] };
};

// The start offset (ms after tickMs) the server sends for a segment starting at startS.
const offsetMs = (startS, tickMs) => Math.round(startS * 1000) - tickMs;

test('a continuation adds the segment the server appended, the one its segment tuple names', () => {
  const first = { clip: 2, start_time_s: 10, x_m: 1, z_m: -2, yaw_rad: 0.7 };
  const next = appended(library, first, 4);  // Walk_forward1 to Stop, one of clip 2's next
  const tickMs = 10100;
  const dt = offsetMs(next.start_time_s, tickMs);
  const continued = new SegmentTrack();
  continued.add(first.clip, first.start_time_s, first.x_m, first.z_m, first.yaw_rad);
  assert.equal(continued.applyContinuation(library, 4, (tickMs + dt) / 1000), true);
  assert.equal(continued.size, 2);
  // Exactly the server's segment: its start is not rounded to the millisecond, nor its
  // placement to the wire's millimetre and 1e-4 rad; the blend is the library's.
  assert.deepEqual(continued.segment(1), { ...next, blend_frames: undefined });
  // The same segment as a version 1 tuple: equal within the wire's resolution.
  const asTuple = { avatar: 1, clip: next.clip, start_offset_ms: dt, x_m: next.x_m, z_m: next.z_m, yaw_rad: next.yaw_rad };
  const wire = decodeServerMessage(encode({ type: 'events', time_ms: tickMs, segments: [asTuple] }));
  assert.equal(wire.ok, true, JSON.stringify(wire.error));
  const tuple = wire.message.segments[0];
  const got = continued.segment(1);
  assert.equal(got.clip, tuple.clip);
  assert.equal(got.blend_frames, tuple.blend_frames);
  assert.ok(Math.abs(got.start_time_s - (tickMs + tuple.start_offset_ms) / 1000) <= 0.0005);
  assert.ok(Math.abs(got.x_m - tuple.x_m) <= 0.0005);
  assert.ok(Math.abs(got.z_m - tuple.z_m) <= 0.0005);
  assert.ok(Math.abs(got.yaw_rad - tuple.yaw_rad) <= 0.00005);
  // And it poses the avatar as the track holding the server's segments does.
  const sent = new SegmentTrack();
  for (const s of [first, next]) sent.add(s.clip, s.start_time_s, s.x_m, s.z_m, s.yaw_rad);
  const want = createPose();
  for (let t = 10; t < next.start_time_s + 1; t += 0.05) {
    sent.poseAt(library, t, want);
    continued.poseAt(library, t, pose);
    assert.deepEqual(Array.from(pose), Array.from(want), `t ${t}`);
  }
});

test('a continuation after left-out segments follows the end it names', () => {
  const { doc, chain } = goesOnDoc();
  const lib = new MotionLibrary(doc, 'goes-on');
  const [a, b, c] = chain;
  const s0 = { clip: a, start_time_s: 1.0, x_m: 1, z_m: 2, yaw_rad: 0.5 };
  const s1 = appended(lib, s0, b);  // left out: a goes on with b
  const s2 = appended(lib, s1, c);  // left out: b goes on with c
  // After c (which does not go on): the implicit b and c are added, then the continuation.
  const afterC = lib.clips.get(c).next.find((n) => n !== c);
  const s3 = appended(lib, s2, afterC);
  const tickMs = Math.round(s2.start_time_s * 1000);
  const track = new SegmentTrack();
  track.add(s0.clip, s0.start_time_s, s0.x_m, s0.z_m, s0.yaw_rad);
  assert.equal(track.applyContinuation(lib, afterC, (tickMs + offsetMs(s3.start_time_s, tickMs)) / 1000), true);
  assert.deepEqual(held(track), [s0, s1, s2, s3].map((s) => ({ ...s, blend_frames: undefined })));
  // After b, where b went on with another clip than c: that clip follows b, and the implicit c
  // (added when time reaches b's end) is replaced.
  const afterB = lib.clips.get(b).next.find((n) => n !== c && n !== b);
  const s2b = appended(lib, s1, afterB);
  const replan = new SegmentTrack();
  replan.add(s0.clip, s0.start_time_s, s0.x_m, s0.z_m, s0.yaw_rad);
  replan.extend(lib, s2.start_time_s + 0.01);
  assert.equal(replan.size, 3);
  assert.equal(replan.applyContinuation(lib, afterB, Math.round(s2b.start_time_s * 1000) / 1000), true);
  assert.deepEqual(held(replan), [s0, s1, s2b].map((s) => ({ ...s, blend_frames: undefined })));
});

test('a continuation no held segment ends at is refused, the track left as it was', () => {
  const { doc, chain } = goesOnDoc();
  const lib = new MotionLibrary(doc, 'goes-on');
  const [a, b] = chain;
  const track = new SegmentTrack();
  track.add(a, 1.0, 1, 2, 0.5);
  const before = held(track);
  const end = 1.0 + lib.advanceSeconds(a) + lib.advanceSeconds(b);  // where the implicit b ends
  for (const endS of [end + 0.01, end - 0.0025, 0.5, 1.0]) {
    assert.equal(track.applyContinuation(lib, 3, endS), false, `end ${endS}`);
    assert.deepEqual(held(track), before, `end ${endS}: the implicit segments up to it are not kept`);
  }
  // Within 2 ms of it, the implicit b is followed (and the implicit c after it replaced).
  assert.equal(track.applyContinuation(lib, 3, end + 0.0015), true);
  assert.deepEqual(held(track).map((s) => s.clip), [a, b, 3]);
  // A segment of a clip the library does not have ends nowhere.
  const unknown = new SegmentTrack();
  unknown.add(999, 1.0, 0, 0, 0);
  assert.equal(unknown.applyContinuation(lib, 3, 1.0), false);
  assert.equal(unknown.size, 1);
});
