// The crowd's geometry: a template of one avatar (its 16 boxes, its health bar's two quads or
// its label's quad), each vertex tagged with its part, repeated for every slot of
// the crowd with the slot's avatar index per vertex, so that one draw covers the whole crowd.
// The templates are plain typed arrays; crowdGeometry() turns one into a BufferGeometry.

import * as THREE from 'three';
import { PART_COUNT, STANDARD_SKELETON } from './skeleton.js';

/**
 * One avatar's 16 boxes in the frame of each part's joint (box centre + half size baked in),
 * 8 corners a box (the material shades flat, so faces need no vertices of their own):
 * {positions: 3 per vertex, parts: the part per vertex, indices: triangles, outward CCW}.
 */
export function figureTemplate(skeleton = STANDARD_SKELETON) {
  return boxesTemplate(skeleton.map((s, part) => ({ part, center: s.box_center, half: s.box_half })));
}

// The coarser figures of the far levels of detail (poseRate.js crowdLevel), boxes in the frame
// of a part's joint of the standard skeleton. Level 1, 11 boxes: the pelvis box reaches up over
// the abdomen (y -0.09 .. 0.3), each forearm down over its hand (0 .. -0.42), each shin down over
// its foot (0 .. -0.47); level 2, 6 boxes: the trunk on the pelvis (y -0.09 .. 0.56, up to the
// neck), the head, each arm on its upper arm down to the fingers (0 .. -0.72), each leg on its
// thigh down to the sole (0 .. -0.91).
const box = (part, center, half) => ({ part, center, half });
const LEVEL_BOXES = [
  null,
  [
    box(0, [0, 0.105, 0], [0.16, 0.195, 0.1]), box(2, [0, 0.13, 0], [0.18, 0.13, 0.11]),
    box(3, [0, 0.125, 0.01], [0.09, 0.125, 0.1]),
    box(4, [0, -0.15, 0], [0.05, 0.15, 0.05]), box(5, [0, -0.21, 0], [0.04, 0.21, 0.04]),
    box(7, [0, -0.15, 0], [0.05, 0.15, 0.05]), box(8, [0, -0.21, 0], [0.04, 0.21, 0.04]),
    box(10, [0, -0.22, 0], [0.07, 0.22, 0.07]), box(11, [0, -0.235, 0.02], [0.05, 0.235, 0.06]),
    box(13, [0, -0.22, 0], [0.07, 0.22, 0.07]), box(14, [0, -0.235, 0.02], [0.05, 0.235, 0.06]),
  ],
  [
    box(0, [0, 0.235, 0], [0.17, 0.325, 0.105]), box(3, [0, 0.125, 0.01], [0.09, 0.125, 0.1]),
    box(4, [0, -0.36, 0], [0.045, 0.36, 0.045]), box(7, [0, -0.36, 0], [0.045, 0.36, 0.045]),
    box(10, [0, -0.455, 0], [0.06, 0.455, 0.06]), box(13, [0, -0.455, 0], [0.06, 0.455, 0.06]),
  ],
];

/** The figure drawn at a level of detail: 0 the 16 boxes, 1 11 boxes, 2 6 boxes. */
export function levelTemplate(level) {
  return level === 0 ? figureTemplate() : boxesTemplate(LEVEL_BOXES[level]);
}

/** Boxes ({part, center, half}, in the part's joint frame) as a template, 8 corners a box. */
export function boxesTemplate(boxes) {
  const positions = new Float32Array(boxes.length * 8 * 3);
  const parts = new Float32Array(boxes.length * 8);
  const indices = [];
  for (let p = 0; p < boxes.length; ++p) {
    const { part, center: c, half: h } = boxes[p];
    for (let k = 0; k < 8; ++k) {
      const v = 8 * p + k;
      positions[3 * v] = c[0] + (k & 1 ? h[0] : -h[0]);
      positions[3 * v + 1] = c[1] + (k & 2 ? h[1] : -h[1]);
      positions[3 * v + 2] = c[2] + (k & 4 ? h[2] : -h[2]);
      parts[v] = part;
    }
    // Each face: axis a, sign s; the corners go round the other two axes (b, c) so that
    // e_b x e_c = e_a faces outward, reversed on the negative side.
    for (let a = 0; a < 3; ++a) {
      const b = (a + 1) % 3;
      const cc = (a + 2) % 3;
      for (const s of [1, 0]) {
        const corner = (u, w) => 8 * p + ((s << a) | (u << b) | (w << cc));
        const quad = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
        if (!s) quad.reverse();
        indices.push(quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]);
      }
    }
  }
  return { positions, parts, indices: Uint16Array.from(indices) };
}

/** One avatar's health bar: a background quad (part 0) and a fill quad (part 1), 1 x 0.08. */
export function barTemplate() {
  const positions = new Float32Array(8 * 3);
  const parts = new Float32Array(8);
  const indices = [];
  for (let q = 0; q < 2; ++q) {
    for (let k = 0; k < 4; ++k) {
      const v = 4 * q + k;
      positions[3 * v] = k & 1 ? 0.5 : -0.5;
      positions[3 * v + 1] = k & 2 ? 0.04 : -0.04;
      parts[v] = q;
    }
    indices.push(4 * q, 4 * q + 1, 4 * q + 3, 4 * q, 4 * q + 3, 4 * q + 2);
  }
  return { positions, parts, indices: Uint16Array.from(indices) };
}

/** One avatar's label: one quad, corners (0..1, 0..1) (the fragment shader draws the glyphs). */
export function labelTemplate() {
  const positions = Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0);
  return { positions, parts: new Float32Array(4), indices: Uint16Array.of(0, 1, 3, 0, 3, 2) };
}

/**
 * The template repeated for `slots` avatars: attributes position, crowdPart and crowdAvatar
 * (the slot), one index buffer; the draw range starts empty (the caller sets it to the count).
 */
export function crowdGeometry(template, slots) {
  const vertices = template.parts.length;
  const positions = new Float32Array(slots * vertices * 3);
  const parts = new Float32Array(slots * vertices);
  const avatars = new Float32Array(slots * vertices);
  const per = template.indices.length;
  const indices = slots * vertices > 65535 ? new Uint32Array(slots * per) : new Uint16Array(slots * per);
  for (let s = 0; s < slots; ++s) {
    positions.set(template.positions, s * vertices * 3);
    parts.set(template.parts, s * vertices);
    avatars.fill(s, s * vertices, (s + 1) * vertices);
    for (let i = 0; i < per; ++i) indices[s * per + i] = s * vertices + template.indices[i];
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('crowdPart', new THREE.BufferAttribute(parts, 1));
  geometry.setAttribute('crowdAvatar', new THREE.BufferAttribute(avatars, 1));
  geometry.setIndex(new THREE.BufferAttribute(indices, 1));
  geometry.setDrawRange(0, 0);
  return geometry;
}

/** Indices drawn per avatar of a template. */
export const indicesPerAvatar = (template) => template.indices.length;
