// The JS pose evaluator (src/motion.js) against the shared pose vectors written from the C++
// (protocol/vectors/segment-poses.json), plus properties that follow from the C++ definitions.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import {
  MotionLibrary, SegmentTrack, POSE_STRIDE, createPose, forwardKinematics, groundOf, placePose,
  sampleClip, segmentPose, wrapAngle,
} from '../../src/motion.js';
import { PART_COUNT, STANDARD_SKELETON } from '../../src/skeleton.js';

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
  track.add(3, 2.0, 0, 0, 0);
  track.add(2, 1.0, 5, 0, 0);
  track.add(13, 3.0, 9, 0, 0);
  assert.equal(track.size, 3);
  assert.equal(track.current(0.5).clip, 2);
  assert.equal(track.current(2.5).clip, 3);
  assert.equal(track.current(99).clip, 13);
  track.add(4, 3.0, 9, 0, 0);  // same start: replaces
  assert.equal(track.size, 3);
  assert.equal(track.current(3.1).clip, 4);
  track.prune(3.5);
  assert.equal(track.size, 2);
  assert.equal(track.current(3.5).clip, 4);
  for (let k = 0; k < 20; ++k) track.add(13, 10 + k, 0, 0, 0);
  assert.equal(track.size, 8);
  assert.equal(track.current(1e9).start_time_s, 29);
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
