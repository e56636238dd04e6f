// The crowd drawn in two draws whatever its size: one mesh holding every slot's 16 boxes and
// one holding every slot's health bar, both reading the pose texture (the PoseBuffer's texels,
// uploaded once per frame) with texelFetch in the vertex shader. The geometry holds the
// PoseBuffer's capacity of avatars (grown in its chunks); the draw range covers the slots in use.

import * as THREE from 'three';
import { barTemplate, crowdGeometry, figureTemplate, indicesPerAvatar } from './crowdGeometry.js';
import { AVATARS_PER_ROW, SHIRT_TEXEL, TEXELS_PER_AVATAR } from './poseBuffer.js';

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
int crowdSlot = int(crowdAvatar + 0.5);
int crowdP = int(crowdPart + 0.5);
vec4 crowdJoint = crowdTexel(crowdSlot, 2 * crowdP);
vec4 crowdQ = crowdTexel(crowdSlot, 2 * crowdP + 1);
vec3 transformed = crowdJoint.xyz + crowdRotate(crowdQ, position);
vCrowdColour = crowdP == 3 || crowdP == 6 || crowdP == 9 ? crowdSkin
  : crowdP >= 10 ? crowdTrousers : crowdTexel(crowdSlot, ${SHIRT_TEXEL}).rgb;
bool crowdHidden = crowdJoint.w < 0.5;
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

function bodyMaterial(poseUniform) {
  const material = new THREE.MeshLambertMaterial({ flatShading: true });
  material.onBeforeCompile = (shader) => {
    shader.uniforms.crowdPose = poseUniform;
    shader.uniforms.crowdSkin = { value: SKIN };
    shader.uniforms.crowdTrousers = { value: TROUSERS };
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>
${POSE_FETCH_GLSL}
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

const FIGURE = figureTemplate();
const BAR = barTemplate();

/** The crowd's bodies and health bars, drawn from a PoseBuffer. */
export class CrowdMesh {
  constructor(scene, poses) {
    this.m_scene = scene;
    this.m_poses = poses;
    this.m_capacity = 0;
    this.m_texture = null;
    /** The pose texture's uniform, shared with the labels. */
    this.poseUniform = { value: null };
    this.m_body = new THREE.Mesh(new THREE.BufferGeometry(), bodyMaterial(this.poseUniform));
    this.m_bars = new THREE.Mesh(new THREE.BufferGeometry(), barMaterial(this.poseUniform));
    for (const mesh of [this.m_body, this.m_bars]) {
      mesh.frustumCulled = false;
      mesh.visible = false;
      scene.add(mesh);
    }
    this.m_bars.renderOrder = 2;
  }

  /** Rebuilds geometry and texture when the PoseBuffer has grown. */
  fit() {
    const poses = this.m_poses;
    if (poses.capacity === this.m_capacity) return;
    this.m_body.geometry.dispose();
    this.m_bars.geometry.dispose();
    this.m_body.geometry = crowdGeometry(FIGURE, poses.capacity);
    this.m_bars.geometry = crowdGeometry(BAR, poses.capacity);
    this.m_texture?.dispose();
    this.m_texture = new THREE.DataTexture(poses.texels, poses.texels.length / 4 / poses.rows, poses.rows,
      THREE.RGBAFormat, THREE.FloatType);
    this.m_texture.minFilter = THREE.NearestFilter;
    this.m_texture.magFilter = THREE.NearestFilter;
    this.m_texture.generateMipmaps = false;
    this.poseUniform.value = this.m_texture;
    this.m_capacity = poses.capacity;
  }

  /** Uploads this frame's pose texture and draws the slots in use. */
  update() {
    this.fit();
    const n = this.m_poses.count;
    this.m_body.geometry.setDrawRange(0, n * indicesPerAvatar(FIGURE));
    this.m_bars.geometry.setDrawRange(0, n * indicesPerAvatar(BAR));
    this.m_body.visible = n > 0;
    this.m_bars.visible = n > 0;
    if (this.m_texture) this.m_texture.needsUpdate = true;
  }
}
