// The followed avatar's neighbours (src/neighbourOverlay.js): which avatars are neighbours,
// where a part's box outline goes (the crowd mesh's placement), and the overlay's boxes at the
// times ahead, posed without touching the tracks the page draws from.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import {
  BOXES_PER_NEIGHBOUR, MAX_NEIGHBOURS, NEIGHBOUR_HORIZON_S, NEIGHBOUR_RADIUS_M, NEIGHBOUR_TIMES_S, NeighbourOverlay,
  selectNeighbours, writeBoxEdges,
} from '../../src/neighbourOverlay.js';
import { figureTemplate } from '../../src/crowdGeometry.js';
import { MotionLibrary, SegmentTrack, createPose, forwardKinematics } from '../../src/motion.js';
import { PART_COUNT } from '../../src/skeleton.js';
import { neighboursText } from '../../src/hud.js';

const repo = fileURLToPath(new URL('../../../', import.meta.url));
const libraryDoc = () => JSON.parse(readFileSync(`${repo}scenarios/motions/default.json`, 'utf8'));
const at = (x, z, y = 0.95) => new THREE.Vector3(x, y, z);

test('the neighbours are the others within the radius on the ground, nearest first, as many as fit', () => {
  const pelvis = new Map([
    [1, at(0, 0)], [2, at(2.9, 0)], [3, at(0, -1, 0.3)], [4, at(3.1, 0)], [5, at(2, 2)], [6, at(0, 3)],
    [7, at(1, 1, 5)],  // high above: the height does not count
  ]);
  const ids = new Int32Array(8);
  const d = new Float64Array(8);
  const n = selectNeighbours(pelvis, 1, 3, ids, d);
  assert.deepEqual(Array.from(ids.subarray(0, n)), [3, 7, 5, 2, 6]);
  assert.ok(Math.abs(d[2] - Math.SQRT2 * 2) < 1e-12);
  for (let i = 1; i < n; ++i) assert.ok(d[i - 1] <= d[i]);
  // A short list keeps the nearest.
  const two = new Int32Array(2);
  assert.equal(selectNeighbours(pelvis, 1, 3, two, new Float64Array(2)), 2);
  assert.deepEqual(Array.from(two), [3, 7]);
  // accept() leaves avatars out; a followed avatar without a pelvis has none.
  assert.equal(selectNeighbours(pelvis, 1, 3, ids, d, (id) => id !== 3 && id !== 7), 3);
  assert.deepEqual(Array.from(ids.subarray(0, 3)), [5, 2, 6]);
  assert.equal(selectNeighbours(pelvis, 99, 3, ids, d), 0);
  assert.equal(selectNeighbours(new Map([[1, at(0, 0)]]), 1, 3, ids, d), 0);
});

test('a box outline is the crowd figure\'s box, rotated by its joint\'s rotation and moved to it', () => {
  const template = figureTemplate();
  const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(0.3, -1.1, 0.7));
  const positions = new Float64Array(3 * PART_COUNT);
  const rotations = new Float64Array(4 * PART_COUNT);
  for (let p = 0; p < PART_COUNT; ++p) {
    positions.set([p * 0.1, 1 + p * 0.01, -p * 0.2], 3 * p);
    rotations.set([q.x, q.y, q.z, q.w], 4 * p);
  }
  const out = new Float32Array(PART_COUNT * 24 * 3);
  for (let p = 0; p < PART_COUNT; ++p) writeBoxEdges(positions, rotations, p, out, 24 * p);
  const v = new THREE.Vector3();
  for (let p = 0; p < PART_COUNT; ++p) {
    // The crowd's corners of this box, placed as the vertex shader does.
    const corners = [];
    for (let k = 0; k < 8; ++k) {
      const o = 3 * (8 * p + k);
      v.set(template.positions[o], template.positions[o + 1], template.positions[o + 2]).applyQuaternion(q);
      corners.push([v.x + positions[3 * p], v.y + positions[3 * p + 1], v.z + positions[3 * p + 2]]);
    }
    const near = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-5);
    const edges = new Set();
    for (let e = 0; e < 24; e += 2) {
      const ends = [0, 1].map((s) => {
        const o = 3 * (24 * p + e + s);
        const k = corners.findIndex((c) => near(c, [out[o], out[o + 1], out[o + 2]]));
        assert.ok(k >= 0, `part ${p}, edge ${e / 2}: an end is no corner of the box`);
        return k;
      });
      const differ = ends[0] ^ ends[1];
      assert.ok(differ === 1 || differ === 2 || differ === 4, `part ${p}: edge ${ends} is no edge of the box`);
      edges.add(Math.min(...ends) * 8 + Math.max(...ends));
    }
    assert.equal(edges.size, 12, `part ${p}: the 12 edges, each once`);
  }
});

// The segments a track holds, as plain records.
const held = (track) => Array.from({ length: track.size }, (_, i) => ({ ...track.segment(i) }));

test('the overlay draws each neighbour at the times ahead, leaving the room\'s tracks as they were', () => {
  // Stand going on with Stand: posing ahead adds implicit segments, and fills a track.
  const doc = libraryDoc();
  const stand = doc.clips.find((c) => c.name === 'Stand');
  stand.goes_on = stand.id;
  const library = new MotionLibrary(doc, 'stand goes on');
  const room = { avatars: new Map() };
  const pelvis = new Map();
  const place = (id, x, z, segments) => {
    const track = new SegmentTrack();
    for (let s = 0; s < segments; ++s) track.add(stand.id, s * library.advanceSeconds(stand.id), x, z, 0.4 * id);
    room.avatars.set(id, { id, track });
    pelvis.set(id, at(x, z));
  };
  place(1, 0, 0, 1);
  place(2, 1, 0, 7);  // nearly full: would give up its oldest when posed 2 s ahead
  place(3, 0, -2.5, 1);
  place(4, 4, 0, 1);  // too far
  place(5, 0.5, 0.5, 0);  // no segments yet: not drawn
  const before = new Map([...room.avatars].map(([id, a]) => [id, held(a.track)]));
  const scene = new THREE.Scene();
  const overlay = new NeighbourOverlay(scene);
  assert.equal(overlay.visible, false);
  assert.equal(overlay.update(room, library, pelvis, 3.5), 0, 'hidden: nothing drawn');
  overlay.show(1);
  const timeS = 3.5;  // avatar 2 is in its last segment: 2 s ahead goes past its end
  assert.equal(overlay.update(room, library, pelvis, timeS), 2 * BOXES_PER_NEIGHBOUR);
  assert.equal(overlay.visible, true);
  assert.deepEqual(overlay.shownIds(), [2, 3]);
  assert.equal(overlay.boxes, 2 * NEIGHBOUR_TIMES_S.length * PART_COUNT);
  for (const [id, a] of room.avatars) assert.deepEqual(held(a.track), before.get(id), `avatar ${id}'s track`);
  // The boxes: neighbour 3 (the second) at the last time ahead, from a pose of its own.
  const lines = scene.children.find((c) => c.isLineSegments);
  assert.equal(lines.geometry.drawRange.count, 2 * BOXES_PER_NEIGHBOUR * 24);
  const track = new SegmentTrack();
  track.copyFrom(room.avatars.get(3).track);
  const pose = createPose();
  track.poseAt(library, timeS + NEIGHBOUR_HORIZON_S, pose);
  const positions = new Float64Array(3 * PART_COUNT);
  const rotations = new Float64Array(4 * PART_COUNT);
  forwardKinematics(pose, positions, rotations);
  const want = new Float32Array(PART_COUNT * 24 * 3);
  for (let p = 0; p < PART_COUNT; ++p) writeBoxEdges(positions, rotations, p, want, 24 * p);
  const first = (BOXES_PER_NEIGHBOUR + (NEIGHBOUR_TIMES_S.length - 1) * PART_COUNT) * 24 * 3;
  assert.deepEqual(lines.geometry.attributes.position.array.subarray(first, first + want.length), want);
  // Fading: each time ahead fainter than the one before.
  const colour = lines.geometry.attributes.color;
  for (let k = 1; k < NEIGHBOUR_TIMES_S.length; ++k) {
    assert.ok(colour.getW(k * PART_COUNT * 24) < colour.getW((k - 1) * PART_COUNT * 24));
  }
  // At most MAX_NEIGHBOURS, the nearest.
  for (let i = 0; i < MAX_NEIGHBOURS + 3; ++i) place(10 + i, 0.1 * (i + 1), 0.1, 1);
  overlay.update(room, library, pelvis, timeS);
  assert.equal(overlay.count, MAX_NEIGHBOURS);
  assert.deepEqual(overlay.shownIds(), Array.from({ length: MAX_NEIGHBOURS }, (_, i) => 10 + i));
  assert.ok(overlay.distances[MAX_NEIGHBOURS - 1] <= NEIGHBOUR_RADIUS_M);
  overlay.hide();
  assert.equal(overlay.visible, false);
  assert.equal(overlay.followed, null);
  assert.deepEqual(overlay.shownIds(), []);
  assert.equal(overlay.boxes, 0);
});

test('the tree panel\'s neighbours line', () => {
  assert.equal(neighboursText(3, 2), 'neighbours 3 (boxes to 2.0 s)');
});
