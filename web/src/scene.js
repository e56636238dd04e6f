// The three.js world: the stage (ground, obstacles of the scene document, moving objects) and
// the avatars as 16-box figures posed from their segment tracks, with health bars and names.
// Instanced meshes and scratch objects: the per-frame update allocates nothing.

import * as THREE from 'three';
import { createPose, forwardKinematics } from './motion.js';
import { PART_COUNT, STANDARD_SKELETON } from './skeleton.js';

const DEG = Math.PI / 180;

/** Renderer, scene and lights, sized to the window. */
export function createRenderer(container) {
  const renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.setSize(container.clientWidth || window.innerWidth, container.clientHeight || window.innerHeight);
  renderer.domElement.id = 'view';
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x9cc4e4);
  scene.fog = new THREE.Fog(0x9cc4e4, 60, 220);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x556644, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(20, 40, 10);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(70, renderer.domElement.width / renderer.domElement.height, 0.05, 500);
  const resize = () => {
    const w = container.clientWidth || window.innerWidth;
    const h = container.clientHeight || window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  window.addEventListener('resize', resize);
  return { renderer, scene, camera };
}

const OBJECT_COLOURS = { static: 0x9a8b74, sliding: 0xc9833a, rotating: 0x6f86b3 };

/** The scene document (bounds, objects, spawns, cameras) drawn as boxes on a ground. */
export class Stage {
  constructor(scene) {
    this.m_scene = scene;
    this.m_group = new THREE.Group();
    scene.add(this.m_group);
    this.m_moving = [];
    /** The scene document. */
    this.doc = null;
  }

  /** Replaces the stage with a scene document. */
  load(doc) {
    this.m_group.clear();
    this.m_moving = [];
    this.doc = doc;
    const [x0, z0] = doc.bounds.min;
    const [x1, z1] = doc.bounds.max;
    const w = x1 - x0;
    const d = z1 - z0;
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(w, d),
      new THREE.MeshLambertMaterial({ color: 0x6f9a55 }));
    ground.rotation.x = -Math.PI / 2;
    ground.position.set((x0 + x1) / 2, 0, (z0 + z1) / 2);
    this.m_group.add(ground);
    const grid = new THREE.GridHelper(Math.max(w, d), Math.round(Math.max(w, d) / 2), 0x3d5f30, 0x55804a);
    grid.position.set((x0 + x1) / 2, 0.005, (z0 + z1) / 2);
    this.m_group.add(grid);
    const edge = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(w, 0.3, d)),
      new THREE.LineBasicMaterial({ color: 0xffffff }));
    edge.position.set((x0 + x1) / 2, 0.15, (z0 + z1) / 2);
    this.m_group.add(edge);
    for (const o of doc.objects ?? []) {
      const pivot = new THREE.Group();
      const material = new THREE.MeshLambertMaterial({ color: OBJECT_COLOURS[o.kind] ?? 0x999999 });
      const origin = o.kind === 'rotating' ? [o.pivot[0], 0, o.pivot[1]] : [0, 0, 0];
      pivot.position.set(origin[0], 0, origin[2]);
      for (const b of o.boxes) {
        const size = [b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]];
        const mesh = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), material);
        mesh.position.set((b.min[0] + b.max[0]) / 2 - origin[0], (b.min[1] + b.max[1]) / 2,
          (b.min[2] + b.max[2]) / 2 - origin[2]);
        pivot.add(mesh);
      }
      this.m_group.add(pivot);
      if (o.kind !== 'static') this.m_moving.push({ o, pivot });
    }
  }

  /** Moves the sliding and rotating objects to room time timeS (the world's laws). */
  update(timeS) {
    for (const { o, pivot } of this.m_moving) {
      if (o.kind === 'rotating') {
        pivot.rotation.y = ((o.phase_deg ?? 0) + o.rate_deg_per_s * timeS) * DEG;
      } else {
        const u = 0.5 * (1 - Math.cos((2 * Math.PI * (timeS + (o.phase_s ?? 0))) / o.period_s));
        pivot.position.set(o.offset[0] * u, o.offset[1] * u, o.offset[2] * u);
      }
    }
  }

  /** A camera spot of the scene ({position, look_at}), or a corner of the field. */
  cameraSpot(index = 0) {
    const cams = this.doc?.cameras ?? [];
    if (cams.length) return cams[index % cams.length];
    const b = this.doc?.bounds ?? { min: [-10, -10], max: [10, 10] };
    return { position: [b.max[0] * 0.8, 1.7, b.max[1] * 0.8], look_at: [0, 1, 0] };
  }
}

// Per-part colours: skin for head and hands, the avatar's shirt for the torso and arms.
const SKIN = new THREE.Color(0xe0b48a);
const TROUSERS = new THREE.Color(0x2f3d5c);
const partTone = (i) => (i === 3 || i === 6 || i === 9 ? 'skin' : i >= 10 ? 'legs' : 'shirt');

/** A label sprite (name and id) drawn once into a canvas texture. */
function makeLabel(text) {
  const canvas = document.createElement('canvas');
  canvas.width = 256;
  canvas.height = 64;
  const g = canvas.getContext('2d');
  g.font = 'bold 34px sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.lineWidth = 6;
  g.strokeStyle = 'rgba(0,0,0,0.7)';
  g.strokeText(text, 128, 32);
  g.fillStyle = '#ffffff';
  g.fillText(text, 128, 32);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({
    map: new THREE.CanvasTexture(canvas), depthWrite: false, transparent: true,
  }));
  sprite.scale.set(1.2, 0.3, 1);
  return sprite;
}

const LABEL_RANGE_M = 35;

/**
 * Every avatar of the room as 16 instanced boxes, posed each frame from its segment track at
 * the room time, with a health bar above the head and a name label.
 */
export class AvatarView {
  constructor(scene) {
    this.m_scene = scene;
    this.m_capacity = 0;
    this.m_boxes = null;
    this.m_bars = null;
    this.m_labels = new Map();
    this.m_pose = createPose();
    this.m_positions = new Float64Array(3 * PART_COUNT);
    this.m_rotations = new Float64Array(4 * PART_COUNT);
    this.m_matrix = new THREE.Matrix4();
    this.m_part = new THREE.Matrix4();
    this.m_local = new THREE.Matrix4();
    this.m_q = new THREE.Quaternion();
    this.m_v = new THREE.Vector3();
    this.m_s = new THREE.Vector3();
    this.m_colour = new THREE.Color();
    this.m_shirt = new THREE.Color();
    this.m_order = [];
    /** World pelvis positions by avatar id, updated every frame (for cameras and picking). */
    this.pelvis = new Map();
    /** World head positions by avatar id. */
    this.head = new Map();
    /** The avatar drawn highlighted (followed), or null. */
    this.selected = null;
  }

  ensureCapacity(avatars) {
    if (avatars <= this.m_capacity) return;
    const capacity = Math.max(32, 2 ** Math.ceil(Math.log2(avatars)));
    if (this.m_boxes) {
      this.m_scene.remove(this.m_boxes, this.m_bars);
      this.m_boxes.dispose();
      this.m_bars.dispose();
    }
    this.m_boxes = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1),
      new THREE.MeshLambertMaterial(), capacity * PART_COUNT);
    this.m_boxes.frustumCulled = false;
    this.m_bars = new THREE.InstancedMesh(new THREE.PlaneGeometry(1, 0.08),
      new THREE.MeshBasicMaterial({ side: THREE.DoubleSide, depthTest: false }), capacity * 2);
    this.m_bars.frustumCulled = false;
    this.m_bars.renderOrder = 2;
    // Colour buffers exist once setColorAt has been called.
    this.m_boxes.setColorAt(0, this.m_colour.set(0xffffff));
    this.m_bars.setColorAt(0, this.m_colour);
    this.m_scene.add(this.m_boxes, this.m_bars);
    this.m_capacity = capacity;
  }

  /** Re-reads the set of avatars and their labels (not per frame: when it changes). */
  sync(room) {
    this.ensureCapacity(room.avatars.size);
    for (const [id, sprite] of this.m_labels) {
      if (!room.avatars.has(id)) {
        this.m_scene.remove(sprite);
        sprite.material.map.dispose();
        sprite.material.dispose();
        this.m_labels.delete(id);
        this.pelvis.delete(id);
        this.head.delete(id);
      }
    }
    for (const a of room.avatars.values()) {
      const pilot = a.pilot !== undefined ? room.players.get(a.pilot) : undefined;
      const text = pilot ? `${pilot.name} #${a.id}` : `#${a.id}`;
      const old = this.m_labels.get(a.id);
      if (old && old.userData.text === text) continue;
      if (old) this.m_scene.remove(old);
      const sprite = makeLabel(text);
      sprite.userData.text = text;
      this.m_scene.add(sprite);
      this.m_labels.set(a.id, sprite);
      if (!this.pelvis.has(a.id)) {
        this.pelvis.set(a.id, new THREE.Vector3());
        this.head.set(a.id, new THREE.Vector3());
      }
    }
  }

  /** Poses every avatar at room time timeS; returns how many were drawn. */
  update(room, library, timeS, camera) {
    if (!this.m_boxes) return 0;
    const pos = this.m_positions;
    const rot = this.m_rotations;
    let n = 0;
    for (const a of room.avatars.values()) {
      if (n >= this.m_capacity) break;
      if (!a.track.poseAt(library, timeS, this.m_pose)) continue;
      forwardKinematics(this.m_pose, pos, rot);
      const hue = ((a.id * 0.618034) % 1);
      this.m_shirt.setHSL(hue, 0.65, a.id === this.selected ? 0.7 : 0.5);
      const matrices = this.m_boxes.instanceMatrix.array;
      const colours = this.m_boxes.instanceColor.array;
      for (let i = 0; i < PART_COUNT; ++i) {
        // The box's world matrix, written straight into the instance buffer (column-major):
        // columns = the part's rotation axes scaled by the box size, origin = its centre.
        const x = rot[4 * i], y = rot[4 * i + 1], z = rot[4 * i + 2], w = rot[4 * i + 3];
        const r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - w * z), r02 = 2 * (x * z + w * y);
        const r10 = 2 * (x * y + w * z), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - w * x);
        const r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
        const part = STANDARD_SKELETON[i];
        const c = part.box_center;
        const h = part.box_half;
        const k = n * PART_COUNT + i;
        const o = 16 * k;
        const sx = 2 * h[0], sy = 2 * h[1], sz = 2 * h[2];
        matrices[o] = r00 * sx; matrices[o + 1] = r10 * sx; matrices[o + 2] = r20 * sx; matrices[o + 3] = 0;
        matrices[o + 4] = r01 * sy; matrices[o + 5] = r11 * sy; matrices[o + 6] = r21 * sy; matrices[o + 7] = 0;
        matrices[o + 8] = r02 * sz; matrices[o + 9] = r12 * sz; matrices[o + 10] = r22 * sz; matrices[o + 11] = 0;
        matrices[o + 12] = pos[3 * i] + r00 * c[0] + r01 * c[1] + r02 * c[2];
        matrices[o + 13] = pos[3 * i + 1] + r10 * c[0] + r11 * c[1] + r12 * c[2];
        matrices[o + 14] = pos[3 * i + 2] + r20 * c[0] + r21 * c[1] + r22 * c[2];
        matrices[o + 15] = 1;
        const tone = partTone(i);
        const colour = tone === 'skin' ? SKIN : tone === 'legs' ? TROUSERS : this.m_shirt;
        colours[3 * k] = colour.r;
        colours[3 * k + 1] = colour.g;
        colours[3 * k + 2] = colour.b;
      }
      const pelvis = this.pelvis.get(a.id);
      if (pelvis) pelvis.set(pos[0], pos[1], pos[2]);
      const head = this.head.get(a.id);
      if (head) head.set(pos[9], pos[10] + 0.3, pos[11]);
      // Health bar: background then fill, facing the camera, above the head.
      const health = Math.max(0, Math.min(1, a.health / a.max_health));
      this.m_v.set(pos[9], pos[10] + 0.45, pos[11]);
      this.m_s.set(0.8, 1, 1);
      this.m_matrix.compose(this.m_v, camera.quaternion, this.m_s);
      this.m_bars.setMatrixAt(2 * n, this.m_matrix);
      this.m_bars.setColorAt(2 * n, this.m_colour.set(0x202020));
      this.m_part.makeTranslation(0.4 * (health - 1), 0, 0.001);
      this.m_matrix.compose(this.m_v, camera.quaternion, this.m_s.set(1, 1, 1));
      this.m_matrix.multiply(this.m_part);
      this.m_local.makeScale(0.8 * Math.max(health, 0.001), 1, 1);
      this.m_matrix.multiply(this.m_local);
      this.m_bars.setMatrixAt(2 * n + 1, this.m_matrix);
      this.m_bars.setColorAt(2 * n + 1, this.m_colour.setHSL(health * 0.33, 0.9, 0.5));
      const label = this.m_labels.get(a.id);
      if (label) {
        label.position.set(pos[9], pos[10] + 0.75, pos[11]);
        label.visible = camera.position.distanceTo(label.position) < LABEL_RANGE_M;
      }
      ++n;
    }
    this.m_boxes.count = n * PART_COUNT;
    this.m_bars.count = 2 * n;
    this.m_boxes.instanceMatrix.needsUpdate = true;
    this.m_boxes.instanceColor.needsUpdate = true;
    this.m_bars.instanceMatrix.needsUpdate = true;
    this.m_bars.instanceColor.needsUpdate = true;
    return n;
  }

  /** The avatar whose pelvis projects nearest to normalised screen point (x, y), or null. */
  pick(camera, ndcX, ndcY, maxNdc = 0.12) {
    let best = null;
    let bestD = maxNdc;
    for (const [id, p] of this.pelvis) {
      this.m_v.copy(p).project(camera);
      if (this.m_v.z > 1 || this.m_v.z < -1) continue;
      const d = Math.hypot(this.m_v.x - ndcX, this.m_v.y - ndcY);
      if (d < bestD) {
        bestD = d;
        best = id;
      }
    }
    return best;
  }
}
