// The crowd drawn in four draws whatever its size: one mesh of bodies per level of detail
// (poseRate.js: the 16-box figure near, coarser ones farther off) and one holding every slot's
// health bar, all reading the pose texture (the PoseBuffer's texels, uploaded once per frame)
// with texelFetch in the vertex shader. A body mesh draws the avatars of its level's draw list
// (written per frame for the avatars in view, in a small float texture, a texel an entry: the
// slot and its shirt colour, which spares the vertex shader a fetch): its geometry's avatar
// index is the place in the list, and the draw range covers the list. The geometries
// hold the PoseBuffer's capacity of avatars (grown in its chunks). A level with no avatar in
// view draws one hidden entry, so that the draws of a frame stay the same.

import * as THREE from 'three';
import { barTemplate, crowdGeometry, indicesPerAvatar, levelTemplate } from './crowdGeometry.js';
import { AVATARS_PER_ROW, SHIRT_TEXEL, TEXELS_PER_AVATAR } from './poseBuffer.js';
import { LEVELS } from './poseRate.js';

/** Entries in a row of the draw-list texture (a power of 2). */
export const LIST_ROW = 256;

/** GLSL: the pose texture and reading an avatar's texels (slot, texel) from it. */
export const POSE_FETCH_GLSL = /* glsl */`
uniform highp sampler2D crowdPose;
attribute float crowdPart;
attribute float crowdAvatar;
vec4 crowdTexel(int slot, int texel) {
  ivec2 at = ivec2((slot & ${AVATARS_PER_ROW - 1}) * ${TEXELS_PER_AVATAR} + texel, slot >> ${Math.log2(AVATARS_PER_ROW)});
  return texelFetch(crowdPose, at, 0);
}
vec3 crowdRotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}
`;

// Per-part colours: skin for head and hands, trousers for the legs, the avatar's shirt for the
// rest (the pelvis, the torso and the arms).
const SKIN = new THREE.Color(0xe0b48a);
const TROUSERS = new THREE.Color(0x2f3d5c);
const BAR_BACKGROUND = new THREE.Color(0x202020);

const BODY_VERTEX = /* glsl */`
int crowdAt = int(crowdAvatar + 0.5) + crowdListStart;
vec4 crowdEntry = texelFetch(crowdList, ivec2(crowdAt & ${LIST_ROW - 1}, crowdAt >> ${Math.log2(LIST_ROW)}), 0);
float crowdListed = crowdEntry.x;
int crowdSlot = int(max(crowdListed, 0.0) + 0.5);
int crowdP = int(crowdPart + 0.5);
vec4 crowdJoint = crowdTexel(crowdSlot, 2 * crowdP);
vec4 crowdQ = crowdTexel(crowdSlot, 2 * crowdP + 1);
vec3 transformed = crowdJoint.xyz + crowdRotate(crowdQ, position);
vCrowdColour = crowdP == 3 || crowdP == 6 || crowdP == 9 ? crowdSkin
  : crowdP >= 10 ? crowdTrousers : crowdEntry.yzw;
bool crowdHidden = crowdJoint.w < 0.5 || crowdListed < 0.0;
`;

// The bar above the head (the head's joint + 0.45 m), facing the camera: the background 0.8 m
// wide, the fill from its left edge over the health fraction, a millimetre nearer.
const BAR_VERTEX = /* glsl */`
int crowdSlot = int(crowdAvatar + 0.5);
vec4 crowdHead = crowdTexel(crowdSlot, 6);
float crowdHealth = crowdTexel(crowdSlot, ${SHIRT_TEXEL}).a;
vec3 crowdLocal = position;
if (crowdPart < 0.5) {
  crowdLocal.x *= 0.8;
  vCrowdColour = crowdBackground;
} else {
  crowdLocal.x = (crowdLocal.x + 0.5) * 0.8 * max(crowdHealth, 0.001) - 0.4;
  crowdLocal.z = 0.001;
  vCrowdColour = crowdSrgbToLinear(crowdHsl(crowdHealth * 0.33, 0.9, 0.5));
}
vec4 mvPosition = viewMatrix * vec4(crowdHead.xyz + vec3(0.0, 0.45, 0.0), 1.0);
mvPosition.xyz += crowdLocal;
gl_Position = projectionMatrix * mvPosition;
if (crowdHead.w < 0.5) gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
`;

// THREE.Color.setHSL and the sRGB transfer function, for the bar's fill colour.
const COLOUR_GLSL = /* glsl */`
vec3 crowdHsl(float h, float s, float l) {
  vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return l + s * (k - 0.5) * (1.0 - abs(2.0 * l - 1.0));
}
vec3 crowdSrgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
`;

function bodyMaterial(poseUniform, listUniform, listStart) {
  const material = new THREE.MeshLambertMaterial({ flatShading: true });
  material.onBeforeCompile = (shader) => {
    shader.uniforms.crowdPose = poseUniform;
    shader.uniforms.crowdList = listUniform;
    shader.uniforms.crowdListStart = listStart;
    shader.uniforms.crowdSkin = { value: SKIN };
    shader.uniforms.crowdTrousers = { value: TROUSERS };
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>
${POSE_FETCH_GLSL}
uniform highp sampler2D crowdList;
uniform int crowdListStart;
uniform vec3 crowdSkin;
uniform vec3 crowdTrousers;
varying vec3 vCrowdColour;`)
      .replace('#include <begin_vertex>', BODY_VERTEX)
      .replace('#include <project_vertex>', `#include <project_vertex>
if (crowdHidden) gl_Position = vec4(0.0, 0.0, 2.0, 1.0);`);
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', '#include <common>\nvarying vec3 vCrowdColour;')
      .replace('#include <color_fragment>', 'diffuseColor.rgb *= vCrowdColour;');
  };
  material.customProgramCacheKey = () => 'feint-crowd-body';
  return material;
}

function barMaterial(poseUniform) {
  const material = new THREE.MeshBasicMaterial({ side: THREE.DoubleSide, depthTest: false });
  material.onBeforeCompile = (shader) => {
    shader.uniforms.crowdPose = poseUniform;
    shader.uniforms.crowdBackground = { value: BAR_BACKGROUND };
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>
${POSE_FETCH_GLSL}
${COLOUR_GLSL}
uniform vec3 crowdBackground;
varying vec3 vCrowdColour;`)
      .replace('#include <begin_vertex>', 'vec3 transformed = position;')
      .replace('#include <project_vertex>', BAR_VERTEX);
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', '#include <common>\nvarying vec3 vCrowdColour;')
      .replace('#include <color_fragment>', 'diffuseColor.rgb *= vCrowdColour;');
  };
  material.customProgramCacheKey = () => 'feint-crowd-bars';
  return material;
}

const FIGURES = Array.from({ length: LEVELS }, (_, level) => levelTemplate(level));
const BAR = barTemplate();

/** The crowd's bodies (a mesh per level of detail) and health bars, drawn from a PoseBuffer. */
export class CrowdMesh {
  constructor(scene, poses) {
    this.m_scene = scene;
    this.m_poses = poses;
    this.m_capacity = 0;
    this.m_texture = null;
    this.m_listTexture = null;
    /** The pose texture's uniform, shared with the labels. */
    this.poseUniform = { value: null };
    this.m_listUniform = { value: null };
    this.m_listStarts = FIGURES.map(() => ({ value: 0 }));
    /**
     * The draw lists, 4 floats an entry (slot, shirt r, g, b): level L's entries from
     * L x capacity on (written by the caller each frame, counts passed to update()).
     */
    this.lists = new Float32Array(0);
    this.m_bodies = FIGURES.map((_, level) => new THREE.Mesh(new THREE.BufferGeometry(),
      bodyMaterial(this.poseUniform, this.m_listUniform, this.m_listStarts[level])));
    this.m_bars = new THREE.Mesh(new THREE.BufferGeometry(), barMaterial(this.poseUniform));
    for (const mesh of [...this.m_bodies, this.m_bars]) {
      mesh.frustumCulled = false;
      mesh.visible = false;
      scene.add(mesh);
    }
    this.m_bars.renderOrder = 2;
  }

  /** Rebuilds geometry and textures when the PoseBuffer has grown. */
  fit() {
    const poses = this.m_poses;
    if (poses.capacity === this.m_capacity) return;
    const capacity = poses.capacity;
    this.m_bodies.forEach((mesh, level) => {
      mesh.geometry.dispose();
      mesh.geometry = crowdGeometry(FIGURES[level], capacity);
      this.m_listStarts[level].value = level * capacity;
    });
    this.m_bars.geometry.dispose();
    this.m_bars.geometry = crowdGeometry(BAR, capacity);
    this.m_texture?.dispose();
    this.m_texture = new THREE.DataTexture(poses.texels, poses.texels.length / 4 / poses.rows, poses.rows,
      THREE.RGBAFormat, THREE.FloatType);
    this.poseUniform.value = nearest(this.m_texture);
    this.lists = new Float32Array(4 * LEVELS * capacity).fill(-1);
    this.m_listTexture?.dispose();
    this.m_listTexture = new THREE.DataTexture(this.lists, LIST_ROW, this.lists.length / 4 / LIST_ROW,
      THREE.RGBAFormat, THREE.FloatType);
    this.m_listUniform.value = nearest(this.m_listTexture);
    this.m_capacity = capacity;
  }

  /**
   * Uploads this frame's pose texture and draw lists, and draws counts[L] avatars of level L's
   * list (one hidden entry when it is empty).
   */
  update(counts) {
    this.fit();
    const n = this.m_poses.count;
    const capacity = this.m_capacity;
    this.m_bodies.forEach((mesh, level) => {
      const k = counts[level];
      if (k === 0 && capacity > 0) this.lists[4 * level * capacity] = -1;
      mesh.geometry.setDrawRange(0, Math.max(k, 1) * indicesPerAvatar(FIGURES[level]));
      mesh.visible = n > 0;
    });
    this.m_bars.geometry.setDrawRange(0, n * indicesPerAvatar(BAR));
    this.m_bars.visible = n > 0;
    if (this.m_texture) this.m_texture.needsUpdate = true;
    if (this.m_listTexture) this.m_listTexture.needsUpdate = true;
  }
}

function nearest(texture) {
  texture.minFilter = THREE.NearestFilter;
  texture.magFilter = THREE.NearestFilter;
  texture.generateMipmaps = false;
  return texture;
}
