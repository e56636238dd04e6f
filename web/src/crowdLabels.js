// Every avatar's name label in one draw: a glyph atlas (printable ASCII, drawn once into a
// canvas), each slot's text as glyph codes in a small byte texture (written when the names
// change, not per frame), and one mesh of a quad per slot, placed above the head read from the
// pose texture, facing the camera, shown within LABEL_RANGE_M; the fragment shader picks each
// of its LABEL_CELLS cells' glyph.

import * as THREE from 'three';
import { crowdGeometry, indicesPerAvatar, labelTemplate } from './crowdGeometry.js';
import { POSE_FETCH_GLSL } from './crowdMesh.js';

/** Characters a label shows (longer texts are cut). */
export const LABEL_CELLS = 16;
/** Labels of avatars farther than this from the camera are not drawn. */
export const LABEL_RANGE_M = 35;
const FIRST_GLYPH = 32;
const GLYPHS = 95;  // ' ' .. '~'
const ATLAS_COLUMNS = 16;
const ATLAS_ROWS = Math.ceil(GLYPHS / ATLAS_COLUMNS);
const CELL_PX = [24, 48];
const CELL_M = [0.085, 0.17];
const LABELS_PER_ROW = 256;  // of the code texture (a power of 2): 4 texels of 4 codes each

/**
 * The glyph codes of a label text, centred in LABEL_CELLS cells, into out (from offset):
 * printable ASCII as is, any other character as '?', blank cells 0.
 */
export function labelCodes(text, out, offset = 0) {
  const shown = text.length > LABEL_CELLS ? text.slice(0, LABEL_CELLS) : text;
  const start = Math.floor((LABEL_CELLS - shown.length) / 2);
  out.fill(0, offset, offset + LABEL_CELLS);
  for (let i = 0; i < shown.length; ++i) {
    const c = shown.charCodeAt(i);
    out[offset + start + i] = c > FIRST_GLYPH && c < FIRST_GLYPH + GLYPHS ? c : c === FIRST_GLYPH ? 0 : 63;
  }
  return out;
}

function glyphAtlas() {
  const canvas = document.createElement('canvas');
  canvas.width = ATLAS_COLUMNS * CELL_PX[0];
  canvas.height = ATLAS_ROWS * CELL_PX[1];
  const g = canvas.getContext('2d');
  g.font = 'bold 38px monospace';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.lineWidth = 6;
  g.strokeStyle = 'rgba(0,0,0,0.7)';
  g.fillStyle = '#ffffff';
  for (let k = 0; k < GLYPHS; ++k) {
    const x = (k % ATLAS_COLUMNS + 0.5) * CELL_PX[0];
    const y = (Math.floor(k / ATLAS_COLUMNS) + 0.5) * CELL_PX[1];
    const ch = String.fromCharCode(FIRST_GLYPH + k);
    g.strokeText(ch, x, y);
    g.fillText(ch, x, y);
  }
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.generateMipmaps = false;
  texture.minFilter = THREE.LinearFilter;
  return texture;
}

// A quad of LABEL_CELLS cells above the head (the head's joint + 0.75 m), facing the camera.
const VERTEX = /* glsl */`
${POSE_FETCH_GLSL}
varying vec2 vCell;
flat varying int vSlot;
void main() {
  int slot = int(crowdAvatar + 0.5);
  vec4 head = crowdTexel(slot, 6);
  vec3 anchor = head.xyz + vec3(0.0, 0.75, 0.0);
  vec4 mvPosition = viewMatrix * vec4(anchor, 1.0);
  mvPosition.xy += (position.xy - 0.5) * vec2(${LABEL_CELLS}.0 * ${CELL_M[0]}, ${CELL_M[1]});
  gl_Position = projectionMatrix * mvPosition;
  vCell = position.xy * vec2(${LABEL_CELLS}.0, 1.0);
  vSlot = slot;
  if (head.w < 0.5 || distance(anchor, cameraPosition) >= ${LABEL_RANGE_M}.0) gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
}
`;

// Each cell shows the glyph of its code (0: blank) from the atlas.
const FRAGMENT = /* glsl */`
uniform sampler2D atlas;
uniform highp usampler2D labelCodes;
varying vec2 vCell;
flat varying int vSlot;
void main() {
  int cell = clamp(int(vCell.x), 0, ${LABEL_CELLS - 1});
  ivec2 at = ivec2((vSlot & ${LABELS_PER_ROW - 1}) * ${LABEL_CELLS / 4} + (cell >> 2), vSlot >> ${Math.log2(LABELS_PER_ROW)});
  int code = int(texelFetch(labelCodes, at, 0)[cell & 3]);
  if (code == 0) discard;
  int glyph = code - ${FIRST_GLYPH};
  vec2 uv = vec2((float(glyph % ${ATLAS_COLUMNS}) + fract(vCell.x)) / ${ATLAS_COLUMNS}.0,
                 1.0 - (float(glyph / ${ATLAS_COLUMNS}) + 1.0 - vCell.y) / ${ATLAS_ROWS}.0);
  gl_FragColor = texture2D(atlas, uv);
  if (gl_FragColor.a < 0.02) discard;
  #include <colorspace_fragment>
}
`;

const LABEL = labelTemplate();

/** The crowd's name labels, slot by slot as the PoseBuffer numbers them. */
export class CrowdLabels {
  constructor(scene, poseUniform) {
    this.m_capacity = 0;
    this.m_codes = null;
    this.m_codesUniform = { value: null };
    this.m_mesh = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.ShaderMaterial({
      uniforms: { crowdPose: poseUniform, labelCodes: this.m_codesUniform, atlas: { value: glyphAtlas() } },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      transparent: true,
      depthWrite: false,
    }));
    this.m_mesh.frustumCulled = false;
    this.m_mesh.visible = false;
    this.m_mesh.renderOrder = 1;
    scene.add(this.m_mesh);
    /** Glyph codes, LABEL_CELLS per slot (write with labelCodes, then call written()). */
    this.codes = new Uint8Array(0);
  }

  /** Holds `capacity` slots (the PoseBuffer's capacity); keeps the codes written so far. */
  fit(capacity) {
    if (capacity === this.m_capacity) return;
    const rows = Math.ceil(capacity / LABELS_PER_ROW);
    const codes = new Uint8Array(rows * LABELS_PER_ROW * LABEL_CELLS);
    codes.set(this.codes.subarray(0, Math.min(codes.length, this.codes.length)));
    this.codes = codes;
    this.m_codes?.dispose();
    this.m_codes = new THREE.DataTexture(codes, (LABELS_PER_ROW * LABEL_CELLS) / 4, rows, THREE.RGBAIntegerFormat, THREE.UnsignedByteType);
    this.m_codes.internalFormat = 'RGBA8UI';
    this.m_codes.minFilter = THREE.NearestFilter;
    this.m_codes.magFilter = THREE.NearestFilter;
    this.m_codes.generateMipmaps = false;
    this.m_codes.needsUpdate = true;
    this.m_codesUniform.value = this.m_codes;
    this.m_mesh.geometry.dispose();
    this.m_mesh.geometry = crowdGeometry(LABEL, capacity);
    this.m_capacity = capacity;
  }

  /** Uploads the codes after they were written. */
  written() {
    if (this.m_codes) this.m_codes.needsUpdate = true;
  }

  /** Draws the first `count` slots. */
  update(count) {
    this.m_mesh.geometry.setDrawRange(0, count * indicesPerAvatar(LABEL));
    this.m_mesh.visible = count > 0;
  }
}
