// The crowd's pure parts: the merged figure geometry (src/crowdGeometry.js), the pose buffer's
// slots and texel layout (src/poseBuffer.js), the far-posing rule, the levels of detail and the
// view test (src/poseRate.js) and the label glyph codes (src/crowdLabels.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { barTemplate, crowdGeometry, figureTemplate, labelTemplate, levelTemplate } from '../../src/crowdGeometry.js';
import {
  AVATARS_PER_ROW, CAPACITY_CHUNK, PoseBuffer, SHIRT_TEXEL, TEXELS_PER_AVATAR, TEXTURE_WIDTH,
} from '../../src/poseBuffer.js';
import {
  AVATAR_RADIUS_M, BOX_BUDGET, EVERY_FRAME_WITHIN_M, LEVEL_BOX_COUNTS, LEVEL_REACH_M, LEVELS, MAX_POSE_INTERVAL,
  REACH_BUCKETS, REACHES_M, crowdLevel, crowdReaches, reachBucket, frustumPlanes, isPoseDue,
  poseInterval, sphereInView,
} from '../../src/poseRate.js';
import { LABEL_CELLS, labelCodes } from '../../src/crowdLabels.js';
import { PART_COUNT, STANDARD_SKELETON } from '../../src/skeleton.js';

test('the figure template holds 16 boxes of their skeleton size, every triangle facing outward', () => {
  const t = figureTemplate();
  assert.equal(t.parts.length, PART_COUNT * 8);
  assert.equal(t.indices.length, PART_COUNT * 36);
  for (let p = 0; p < PART_COUNT; ++p) {
    const { box_center: c, box_half: h } = STANDARD_SKELETON[p];
    for (let k = 0; k < 8; ++k) {
      const v = 8 * p + k;
      assert.equal(t.parts[v], p);
      for (let axis = 0; axis < 3; ++axis) {
        assert.ok(Math.abs(Math.abs(t.positions[3 * v + axis] - c[axis]) - h[axis]) < 1e-6);
      }
    }
  }
  const at = (i) => [t.positions[3 * i], t.positions[3 * i + 1], t.positions[3 * i + 2]];
  for (let f = 0; f < t.indices.length; f += 3) {
    const [a, b, c] = [at(t.indices[f]), at(t.indices[f + 1]), at(t.indices[f + 2])];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const box = STANDARD_SKELETON[t.parts[t.indices[f]]];
    const out = [a[0] - box.box_center[0], a[1] - box.box_center[1], a[2] - box.box_center[2]];
    assert.ok(n[0] * out[0] + n[1] * out[1] + n[2] * out[2] > 0, `triangle ${f / 3} faces inward`);
    assert.ok(t.parts[t.indices[f]] === t.parts[t.indices[f + 1]] && t.parts[t.indices[f]] === t.parts[t.indices[f + 2]]);
  }
});

test('the crowd geometry repeats a template per slot, each copy tagged with its slot', () => {
  for (const template of [figureTemplate(), barTemplate(), labelTemplate()]) {
    const slots = 3;
    const g = crowdGeometry(template, slots);
    const vertices = template.parts.length;
    assert.equal(g.getAttribute('position').count, slots * vertices);
    assert.equal(g.index.count, slots * template.indices.length);
    assert.deepEqual(g.drawRange, { start: 0, count: 0 });
    const avatar = g.getAttribute('crowdAvatar').array;
    const part = g.getAttribute('crowdPart').array;
    for (let i = 0; i < g.index.count; ++i) {
      const v = g.index.array[i];
      const s = Math.floor(i / template.indices.length);
      assert.equal(avatar[v], s);
      assert.equal(part[v], template.parts[template.indices[i % template.indices.length]]);
    }
  }
  // Past 65535 vertices the index is 32-bit.
  assert.ok(crowdGeometry(figureTemplate(), 1024).index.array instanceof Uint32Array);
});

const positions = (base) => Float64Array.from({ length: 3 * PART_COUNT }, (_, i) => base + i);
const rotations = (base) => Float64Array.from({ length: 4 * PART_COUNT }, (_, i) => base + i / 100);

test('pose buffer: slots are dense, grow in chunks and keep their data when the last moves in', () => {
  const b = new PoseBuffer();
  assert.equal(b.add(7), 0);
  assert.equal(b.add(9), 1);
  assert.equal(b.add(7), 0);
  assert.equal(b.capacity, CAPACITY_CHUNK);
  assert.equal(b.rows * AVATARS_PER_ROW, CAPACITY_CHUNK);
  assert.equal(TEXTURE_WIDTH, AVATARS_PER_ROW * TEXELS_PER_AVATAR);
  assert.equal(b.texels.length, 4 * TEXTURE_WIDTH * b.rows);
  assert.equal(b.drawn(1), false);
  b.writePose(1, positions(100), rotations(5), 12);
  b.writeLook(1, 0.1, 0.2, 0.3, 1.5);
  assert.equal(b.drawn(1), true);
  const texel = (slot, t) => Array.from(b.texels.subarray(4 * (slot * TEXELS_PER_AVATAR + t), 4 * (slot * TEXELS_PER_AVATAR + t) + 4));
  assert.deepEqual(texel(1, 2 * 3), [109, 110, 111, 1]);  // part 3's joint
  assert.deepEqual(texel(1, 2 * 3 + 1), [5.12, 5.13, 5.14, 5.15].map(Math.fround));
  assert.deepEqual(texel(1, SHIRT_TEXEL), [0.1, 0.2, 0.3, 1].map(Math.fround));
  b.remove(7);
  assert.equal(b.count, 1);
  assert.equal(b.slotOf.get(9), 0);
  assert.equal(b.slotOf.has(7), false);
  assert.equal(b.drawn(0), true);
  assert.deepEqual(texel(0, 2 * 3), [109, 110, 111, 1]);
  assert.deepEqual(Array.from(b.pelvis.subarray(0, 3)), [100, 101, 102]);
  assert.equal(b.posedFrame[0], 12);
  assert.deepEqual(b.joint(0, 3, [0, 0, 0]), [109, 110, 111]);
  // A new avatar in a reused slot starts blank and never posed.
  assert.equal(b.add(11), 1);
  assert.equal(b.drawn(1), false);
  assert.equal(b.posedFrame[1], -1);
  for (let id = 100; id < 100 + CAPACITY_CHUNK; ++id) b.add(id);
  assert.equal(b.capacity, 2 * CAPACITY_CHUNK);
  assert.deepEqual(texel(0, 2 * 3), [109, 110, 111, 1]);
});

test('far avatars are posed less often, the interval doubling with the distance, staggered by slot', () => {
  const near = EVERY_FRAME_WITHIN_M;
  assert.equal(poseInterval(0), 1);
  assert.equal(poseInterval(NaN), 1);
  assert.equal(poseInterval(near - 0.01), 1);
  assert.equal(poseInterval(near), 2);
  assert.equal(poseInterval(2 * near - 0.01), 2);
  assert.equal(poseInterval(2 * near), 4);
  assert.equal(poseInterval(4 * near), MAX_POSE_INTERVAL);
  assert.equal(poseInterval(1e6), MAX_POSE_INTERVAL);
  for (const interval of [1, 2, 4, 8]) {
    for (let slot = 0; slot < 8; ++slot) {
      let due = 0;
      for (let frame = 0; frame < 16; ++frame) if (isPoseDue(frame, slot, interval)) ++due;
      assert.equal(due, 16 / interval);
    }
    for (let frame = 0; frame < 8; ++frame) {
      let due = 0;
      for (let slot = 0; slot < 64; ++slot) if (isPoseDue(frame, slot, interval)) ++due;
      assert.equal(due, 64 / interval);
    }
  }
});

test('label codes: centred ASCII, other characters as ?, blanks 0, cut to the cells', () => {
  const out = new Uint8Array(2 * LABEL_CELLS).fill(9);
  labelCodes('ab #1', out, LABEL_CELLS);
  assert.deepEqual(Array.from(out.subarray(0, LABEL_CELLS)), new Array(LABEL_CELLS).fill(9));
  const start = Math.floor((LABEL_CELLS - 5) / 2);
  const expected = new Array(LABEL_CELLS).fill(0);
  expected.splice(start, 5, 97, 98, 0, 35, 49);
  assert.deepEqual(Array.from(out.subarray(LABEL_CELLS)), expected);
  labelCodes('é', out);
  assert.equal(out[Math.floor((LABEL_CELLS - 1) / 2)], 63);
  labelCodes('x'.repeat(40), out);
  assert.deepEqual(Array.from(out.subarray(0, LABEL_CELLS)), new Array(LABEL_CELLS).fill(120));
});

// Every triangle of a template faces away from its box's centre, and its three corners are of one part.
function assertOutward(t) {
  const at = (i) => [t.positions[3 * i], t.positions[3 * i + 1], t.positions[3 * i + 2]];
  for (let f = 0; f < t.indices.length; f += 3) {
    const box = Math.floor(t.indices[f] / 8);
    const centre = [0, 1, 2].map((k) => {
      let sum = 0;
      for (let v = 8 * box; v < 8 * box + 8; ++v) sum += t.positions[3 * v + k];
      return sum / 8;
    });
    const [a, b, c] = [at(t.indices[f]), at(t.indices[f + 1]), at(t.indices[f + 2])];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const out = [a[0] - centre[0], a[1] - centre[1], a[2] - centre[2]];
    assert.ok(n[0] * out[0] + n[1] * out[1] + n[2] * out[2] > 0, `triangle ${f / 3} faces inward`);
    assert.ok(t.parts[t.indices[f]] === t.parts[t.indices[f + 1]] && t.parts[t.indices[f]] === t.parts[t.indices[f + 2]]);
    assert.ok(Math.floor(t.indices[f + 1] / 8) === box && Math.floor(t.indices[f + 2] / 8) === box);
  }
}

test('the far levels draw coarser figures: 16, 11 and 6 boxes, 8 corners each, facing outward', () => {
  assert.equal(LEVELS, 3);
  const boxes = [16, 11, 6];
  assert.deepEqual(Array.from(levelTemplate(0).positions), Array.from(figureTemplate().positions));
  for (let level = 0; level < LEVELS; ++level) {
    const t = levelTemplate(level);
    assert.equal(t.parts.length, boxes[level] * 8);
    assert.equal(t.indices.length, boxes[level] * 36);
    assertOutward(t);
    const parts = new Set(t.parts);
    for (const p of parts) assert.ok(Number.isInteger(p) && p >= 0 && p < PART_COUNT);
    // The trunk's pelvis box and the head are in every level.
    assert.ok(parts.has(0) && parts.has(3));
  }
  // Level 2's trunk reaches from the pelvis box's bottom to the chest's top (0.56 m above the pelvis joint).
  const trunk = levelTemplate(2);
  const ys = Array.from({ length: 8 }, (_, k) => trunk.positions[3 * k + 1]);
  assert.ok(Math.abs(Math.min(...ys) + 0.09) < 1e-6 && Math.abs(Math.max(...ys) - 0.56) < 1e-6);
});

test('the level of detail grows with the distance: 16 boxes near, coarser from each reach on', () => {
  assert.deepEqual(LEVEL_REACH_M, [15, 30]);
  assert.equal(crowdLevel(0), 0);
  assert.equal(crowdLevel(LEVEL_REACH_M[0] - 0.01), 0);
  assert.equal(crowdLevel(LEVEL_REACH_M[0]), 1);
  assert.equal(crowdLevel(LEVEL_REACH_M[1] - 0.01), 1);
  assert.equal(crowdLevel(LEVEL_REACH_M[1]), 2);
  assert.equal(crowdLevel(1e6), 2);
  assert.equal(crowdLevel(NaN), 0);
  // Near avatars are posed every frame and drawn in full.
  for (const reaches of REACHES_M) assert.ok(reaches[0] >= EVERY_FRAME_WITHIN_M);
  // Other reaches move the levels.
  assert.equal(crowdLevel(12, [10, 18]), 1);
  assert.equal(crowdLevel(18, [10, 18]), 2);
  // Each level's figure has the boxes the budget counts.
  for (let level = 0; level < LEVELS; ++level) {
    assert.equal(levelTemplate(level).positions.length / 24, LEVEL_BOX_COUNTS[level]);
  }
});

test('the reaches are the finest whose boxes fit the budget, for the avatars in view by distance', () => {
  const counts = new Int32Array(REACH_BUCKETS);
  // Nothing in view, or a few avatars: drawn in full wherever they stand.
  assert.deepEqual(crowdReaches(counts), REACHES_M[0]);
  counts[reachBucket(5)] = 12;
  counts[reachBucket(25)] = 20;
  assert.deepEqual(crowdReaches(counts), REACHES_M[0]);  // 12 x 16 + 20 x 11 boxes
  // 200 avatars 22-40 m off, as the open field's first camera spot sees a fill of 200.
  counts.fill(0);
  for (let i = 0; i < 200; ++i) ++counts[reachBucket(22 + (18 * i) / 200)];
  const reaches = crowdReaches(counts);
  assert.notDeepEqual(reaches, REACHES_M[0]);  // 200 x 11 boxes at 15 and 30 m: over the budget
  let boxes = 0;
  for (let b = 0; b < REACH_BUCKETS; ++b) boxes += counts[b] * LEVEL_BOX_COUNTS[crowdLevel(b, reaches)];
  assert.ok(boxes <= BOX_BUDGET, `${boxes} boxes at ${reaches}`);
  // The finest that fits: the reaches before it do not.
  const finer = REACHES_M[REACHES_M.indexOf(reaches) - 1];
  let finerBoxes = 0;
  for (let b = 0; b < REACH_BUCKETS; ++b) finerBoxes += counts[b] * LEVEL_BOX_COUNTS[crowdLevel(b, finer)];
  assert.ok(finerBoxes > BOX_BUDGET);
  // A crowd that nothing fits: the coarsest; distances beyond the last bucket count in it.
  counts.fill(0);
  counts[reachBucket(1e6)] = 1000;
  assert.equal(reachBucket(1e6), REACH_BUCKETS - 1);
  assert.equal(reachBucket(NaN), 0);
  assert.deepEqual(crowdReaches(counts), REACHES_M[REACHES_M.length - 1]);
});

test('the view test keeps the avatars in the camera\'s frustum and agrees with three.js', () => {
  const camera = new THREE.PerspectiveCamera(70, 640 / 360, 0.05, 500);
  camera.position.set(0, 1.7, 30);
  camera.lookAt(0, 1, 0);
  camera.updateMatrixWorld();
  const m = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  const planes = frustumPlanes(m.elements, new Float64Array(24));
  for (let k = 0; k < 6; ++k) assert.ok(Math.abs(Math.hypot(planes[4 * k], planes[4 * k + 1], planes[4 * k + 2]) - 1) < 1e-9);
  const r = AVATAR_RADIUS_M;
  assert.equal(sphereInView(planes, 0, 1, 0, r), true);         // straight ahead
  assert.equal(sphereInView(planes, 0, 1, 35, r), false);       // behind the camera
  assert.equal(sphereInView(planes, 0, 1, 31, r), true);        // just behind, but its sphere reaches the near plane
  assert.equal(sphereInView(planes, 60, 1, 25, r), false);      // far to the right
  assert.equal(sphereInView(planes, 0, 1, -480, r), false);     // beyond the far plane (500 m)
  // Against three.js's Frustum on a grid of spheres.
  const frustum = new THREE.Frustum().setFromProjectionMatrix(m);
  const sphere = new THREE.Sphere(new THREE.Vector3(), r);
  let inside = 0;
  for (let x = -60; x <= 60; x += 3) {
    for (let z = -60; z <= 60; z += 3) {
      sphere.center.set(x, 1, z);
      const ours = sphereInView(planes, x, 1, z, r);
      assert.equal(ours, frustum.intersectsSphere(sphere), `sphere at (${x}, 1, ${z})`);
      if (ours) ++inside;
    }
  }
  assert.ok(inside > 100 && inside < 41 * 41);
});
