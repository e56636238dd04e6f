// The predicted boxes of a followed avatar's neighbours, as the server's avoidance sees them:
// every other avatar whose pelvis stands within NEIGHBOUR_RADIUS_M of the followed avatar's (on
// the ground plane; the MAX_NEIGHBOURS nearest), drawn as its 16 part boxes at NEIGHBOUR_TIMES_S
// ahead on its committed segment track (the last at the avoidance horizon,
// avoid_avatars_horizon_s), outlined, fading with time ahead. One LineSegments of a fixed cap
// of boxes (12 edges a box), written on the CPU each frame; nothing allocated per frame.

import * as THREE from 'three';
import { createPose, forwardKinematics, SegmentTrack } from './motion.js';
import { PART_COUNT, STANDARD_SKELETON } from './skeleton.js';

/** Neighbours are the avatars whose pelvis is this near the followed avatar's (metres, x-z). */
export const NEIGHBOUR_RADIUS_M = 3;
/** Most neighbours drawn (the nearest). */
export const MAX_NEIGHBOURS = 8;
/** Times ahead of now a neighbour is drawn at (seconds); the last is the avoidance horizon. */
export const NEIGHBOUR_TIMES_S = Object.freeze([0.5, 1.0, 1.5, 2.0]);
/** How far ahead the boxes go (seconds): the server's avoid_avatars_horizon_s. */
export const NEIGHBOUR_HORIZON_S = NEIGHBOUR_TIMES_S[NEIGHBOUR_TIMES_S.length - 1];
/** Boxes one neighbour is drawn with: 16 parts at each time. */
export const BOXES_PER_NEIGHBOUR = NEIGHBOUR_TIMES_S.length * PART_COUNT;
/** Most boxes drawn. */
export const MAX_NEIGHBOUR_BOXES = MAX_NEIGHBOURS * BOXES_PER_NEIGHBOUR;

const VERTICES_PER_BOX = 24;  // 12 edges
const COLOUR = new THREE.Color(0xffa020);
const NEAR_ALPHA = 0.95;
const FAR_ALPHA = 0.2;

// A box's 12 edges as pairs of its corners (corner k: bit 0 +x, bit 1 +y, bit 2 +z).
const BOX_EDGES = (() => {
  const edges = [];
  for (let axis = 0; axis < 3; ++axis) {
    for (let k = 0; k < 8; ++k) if (!(k & (1 << axis))) edges.push(k, k | (1 << axis));
  }
  return Uint8Array.from(edges);
})();

/**
 * The neighbours of avatar `followed`: the ids of `pelvis` (a Map id -> {x, y, z}, world
 * metres) other than it whose pelvis is within radiusM of its pelvis on the ground plane (x-z),
 * and for which accept(id) holds (when given), nearest first, written into outIds (and their
 * distances into outDistances), as many as they hold. Returns how many; 0 when `followed` has
 * no pelvis.
 */
export function selectNeighbours(pelvis, followed, radiusM, outIds, outDistances, accept = null) {
  const f = pelvis.get(followed);
  if (!f) return 0;
  const cap = outIds.length;
  let count = 0;
  for (const id of pelvis.keys()) {
    if (id === followed || (accept !== null && !accept(id))) continue;
    const p = pelvis.get(id);
    const d = Math.hypot(p.x - f.x, p.z - f.z);
    if (!(d <= radiusM)) continue;
    // Insertion into the sorted list, the farthest dropped when it is full.
    let i;
    if (count < cap) {
      i = count++;
    } else {
      if (!(d < outDistances[cap - 1])) continue;
      i = cap - 1;
    }
    while (i > 0 && outDistances[i - 1] > d) {
      outIds[i] = outIds[i - 1];
      outDistances[i] = outDistances[i - 1];
      --i;
    }
    outIds[i] = id;
    outDistances[i] = d;
  }
  return count;
}

/**
 * Writes the 12 edges (24 vertices, 3 numbers each) of part `part`'s box of `skeleton`, placed
 * at its joint position (positions, 3 a part) and rotation (rotations, 4 a part: x, y, z, w),
 * into out from vertex offset `at` (numbers at 3 x at): the crowd mesh's placement, the box's
 * centre and half size in the joint's frame, rotated by the joint's rotation, then moved to it.
 */
export function writeBoxEdges(positions, rotations, part, out, at, skeleton = STANDARD_SKELETON) {
  const { box_center: c, box_half: h } = skeleton[part];
  const jx = positions[3 * part], jy = positions[3 * part + 1], jz = positions[3 * part + 2];
  const qx = rotations[4 * part], qy = rotations[4 * part + 1], qz = rotations[4 * part + 2];
  const qw = rotations[4 * part + 3];
  for (let e = 0; e < VERTICES_PER_BOX; ++e) {
    const k = BOX_EDGES[e];
    const vx = c[0] + (k & 1 ? h[0] : -h[0]);
    const vy = c[1] + (k & 2 ? h[1] : -h[1]);
    const vz = c[2] + (k & 4 ? h[2] : -h[2]);
    // v rotated by q: v + w t + u x t, t = 2 u x v (u = (qx, qy, qz)), as crowdRotate.
    const tx = 2 * (qy * vz - qz * vy);
    const ty = 2 * (qz * vx - qx * vz);
    const tz = 2 * (qx * vy - qy * vx);
    const o = 3 * (at + e);
    out[o] = jx + vx + qw * tx + (qy * tz - qz * ty);
    out[o + 1] = jy + vy + qw * ty + (qz * tx - qx * tz);
    out[o + 2] = jz + vz + qw * tz + (qx * ty - qy * tx);
  }
}

/** The neighbours' predicted boxes of the followed avatar in the scene (show/update/hide). */
export class NeighbourOverlay {
  constructor(scene) {
    this.m_positionBuffer = new Float32Array(MAX_NEIGHBOUR_BOXES * VERTICES_PER_BOX * 3);
    // The colours never change: a box's time ahead is fixed by its place (neighbour, time, part).
    const colours = new Float32Array(MAX_NEIGHBOUR_BOXES * VERTICES_PER_BOX * 4);
    for (let b = 0; b < MAX_NEIGHBOUR_BOXES; ++b) {
      const k = Math.floor(b / PART_COUNT) % NEIGHBOUR_TIMES_S.length;
      const alpha = NEAR_ALPHA + ((FAR_ALPHA - NEAR_ALPHA) * k) / Math.max(1, NEIGHBOUR_TIMES_S.length - 1);
      for (let v = 0; v < VERTICES_PER_BOX; ++v) {
        colours.set([COLOUR.r, COLOUR.g, COLOUR.b, alpha], 4 * (b * VERTICES_PER_BOX + v));
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(this.m_positionBuffer, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 4));
    geometry.setDrawRange(0, 0);
    this.m_lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({
      vertexColors: true, transparent: true, depthTest: false, depthWrite: false,
    }));
    this.m_lines.renderOrder = 2;
    this.m_lines.frustumCulled = false;
    this.m_lines.visible = false;
    scene.add(this.m_lines);
    this.m_track = new SegmentTrack();  // a neighbour's track, copied to be posed ahead
    this.m_pose = createPose();
    this.m_positions = new Float64Array(3 * PART_COUNT);
    this.m_rotations = new Float64Array(4 * PART_COUNT);
    this.m_room = null;
    // Only avatars of the room with segments are neighbours (bound once: no closure per frame).
    this.m_accept = (id) => this.m_room.avatars.get(id)?.track.size > 0;
    /** The avatar whose neighbours are drawn, or null (hidden). */
    this.followed = null;
    /** The neighbours drawn, nearest first: ids[0 .. count). */
    this.ids = new Int32Array(MAX_NEIGHBOURS);
    /** Their ground distances to the followed avatar's pelvis (metres). */
    this.distances = new Float64Array(MAX_NEIGHBOURS);
    /** How many neighbours are drawn. */
    this.count = 0;
    /** Boxes drawn: count x NEIGHBOUR_TIMES_S.length x 16. */
    this.boxes = 0;
    /** How far ahead the boxes go (seconds). */
    this.horizon_s = NEIGHBOUR_HORIZON_S;
  }

  /** Whether the boxes are in the scene (an avatar followed). */
  get visible() {
    return this.m_lines.visible;
  }

  /** The ids of the neighbours drawn, nearest first (a new array: for tests, not per frame). */
  shownIds() {
    return Array.from(this.ids.subarray(0, this.count));
  }

  /** Draws the neighbours of avatar `followed` from now on (update() poses them each frame). */
  show(followed) {
    this.followed = followed;
    this.count = 0;
    this.boxes = 0;
    this.m_lines.geometry.setDrawRange(0, 0);
    this.m_lines.visible = true;
  }

  /** Hides the boxes (following stopped). */
  hide() {
    this.followed = null;
    this.count = 0;
    this.boxes = 0;
    this.m_lines.geometry.setDrawRange(0, 0);
    this.m_lines.visible = false;
  }

  /**
   * Picks the followed avatar's neighbours by the pelvis positions drawn (pelvis: AvatarView's
   * Map id -> Vector3) and writes their boxes at timeS + NEIGHBOUR_TIMES_S on their tracks in
   * `room`. Each track is posed through a copy: poseAt extends the track it poses with implicit
   * segments up to the time asked, and a full track gives up its oldest record for one, which
   * the pose at now may still blend from. Does nothing while hidden. Returns the boxes drawn.
   */
  update(room, library, pelvis, timeS) {
    if (this.followed === null) return 0;
    this.m_room = room;
    const count = selectNeighbours(pelvis, this.followed, NEIGHBOUR_RADIUS_M, this.ids, this.distances, this.m_accept);
    const out = this.m_positionBuffer;
    let boxes = 0;
    for (let n = 0; n < count; ++n) {
      const track = this.m_track;
      track.copyFrom(room.avatars.get(this.ids[n]).track);
      for (let k = 0; k < NEIGHBOUR_TIMES_S.length; ++k) {
        track.poseAt(library, timeS + NEIGHBOUR_TIMES_S[k], this.m_pose);
        forwardKinematics(this.m_pose, this.m_positions, this.m_rotations);
        for (let part = 0; part < PART_COUNT; ++part) {
          writeBoxEdges(this.m_positions, this.m_rotations, part, out, boxes * VERTICES_PER_BOX);
          ++boxes;
        }
      }
    }
    this.count = count;
    this.boxes = boxes;
    const geometry = this.m_lines.geometry;
    geometry.setDrawRange(0, boxes * VERTICES_PER_BOX);
    if (boxes > 0) geometry.attributes.position.needsUpdate = true;
    return boxes;
  }
}
