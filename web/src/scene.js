// The three.js world: the stage (ground, obstacles of the scene document, moving objects) and
// the avatars as 16-box figures posed from their segment tracks, with health bars and names,
// the whole crowd in a constant number of draws. The per-frame update allocates nothing.

import * as THREE from 'three';
import { createPose, forwardKinematics } from './motion.js';
import { PART_COUNT } from './skeleton.js';
import { PoseBuffer, SHIRT_TEXEL, TEXELS_PER_AVATAR } from './poseBuffer.js';
import { CrowdMesh } from './crowdMesh.js';
import { CrowdLabels, LABEL_CELLS, labelCodes } from './crowdLabels.js';
import {
  AVATAR_RADIUS_M, LEVELS, LEVEL_REACH_M, MAX_POSE_INTERVAL, REACH_BUCKETS, crowdLevel, crowdReaches, reachBucket, frustumPlanes, isPoseDue, poseInterval, sphereInView,
} from './poseRate.js';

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

/**
 * Every avatar of the room, drawn as a crowd in a constant number of draws (CrowdMesh: bodies
 * and health bars; CrowdLabels: names), posed from its segment track at the room time into the
 * PoseBuffer, near avatars every frame and far ones less often (poseRate.js); only the
 * avatars in the camera's view are drawn, each at the level of detail of its distance (an
 * avatar out of view is posed every MAX_POSE_INTERVAL frames).
 */
export class AvatarView {
  constructor(scene) {
    this.m_poses = new PoseBuffer();
    this.m_mesh = new CrowdMesh(scene, this.m_poses);
    this.m_labels = new CrowdLabels(scene, this.m_mesh.poseUniform);
    this.m_pose = createPose();
    this.m_positions = new Float64Array(3 * PART_COUNT);
    this.m_rotations = new Float64Array(4 * PART_COUNT);
    this.m_shirts = new Float32Array(0);
    this.m_colour = new THREE.Color();
    this.m_v = new THREE.Vector3();
    this.m_frame = 0;
    this.m_viewProjection = new THREE.Matrix4();
    this.m_planes = new Float64Array(24);
    /** Avatars of each level of detail drawn in the last frame (in view). */
    this.levels = new Int32Array(LEVELS);
    /** The reaches of the levels of detail in the last frame (poseRate.js, crowdReaches). */
    this.reaches = LEVEL_REACH_M;
    this.m_reach_counts = new Int32Array(REACH_BUCKETS);  // avatars in view by distance
    /** World pelvis positions by avatar id, updated when the avatar is posed (cameras, picking). */
    this.pelvis = new Map();
    /** World head positions by avatar id. */
    this.head = new Map();
    // Each avatar as last synced and its spawn count: one that spawned again (a respawn, or a
    // new avatar of the id after it left the interest) is posed anew at once.
    this.m_seen = new Map();
    /** The avatar drawn highlighted (followed), or null. */
    this.selected = null;
    /** Avatars posed in the last frame (the others kept their pose). */
    this.posed = 0;
    /** Avatars with a pose, drawn in the last frame when in the camera's view. */
    this.drawn = 0;
    /** Avatars in the camera's view in the last frame (drawn, at their level of detail). */
    this.inView = 0;
  }

  /**
   * Re-reads the set of avatars and their labels (not per frame: when it changes, or an avatar
   * is knocked out or respawns: its label reads "KO" while it lies).
   */
  sync(room) {
    const poses = this.m_poses;
    for (const id of [...poses.slotOf.keys()]) {
      if (room.avatars.has(id)) continue;
      poses.remove(id);
      this.m_seen.delete(id);
      this.pelvis.delete(id);
      this.head.delete(id);
    }
    for (const a of room.avatars.values()) {
      poses.add(a.id);
      const seen = this.m_seen.get(a.id);
      if (seen !== undefined && (seen.avatar !== a || seen.spawns !== a.spawns)) poses.restart(a.id);
      if (seen === undefined || seen.avatar !== a) this.m_seen.set(a.id, { avatar: a, spawns: a.spawns });
      else seen.spawns = a.spawns;
      if (!this.pelvis.has(a.id)) {
        this.pelvis.set(a.id, new THREE.Vector3());
        this.head.set(a.id, new THREE.Vector3());
      }
    }
    this.m_mesh.fit();
    this.m_labels.fit(poses.capacity);
    if (this.m_shirts.length !== 3 * poses.capacity) this.m_shirts = new Float32Array(3 * poses.capacity);
    for (const a of room.avatars.values()) {
      const slot = poses.slotOf.get(a.id);
      const pilot = a.pilot !== undefined ? room.players.get(a.pilot) : undefined;
      const label = pilot ? `${pilot.name} #${a.id}` : `#${a.id}`;
      labelCodes(a.knocked_out ? `KO ${label}` : label, this.m_labels.codes, slot * LABEL_CELLS);
      this.m_colour.setHSL((a.id * 0.618034) % 1, 0.65, 0.5);
      this.m_shirts[3 * slot] = this.m_colour.r;
      this.m_shirts[3 * slot + 1] = this.m_colour.g;
      this.m_shirts[3 * slot + 2] = this.m_colour.b;
    }
    this.m_labels.written();
  }

  /** Poses the avatars due at room time timeS; returns how many have a pose (drawn when in view). */
  update(room, library, timeS, camera) {
    const poses = this.m_poses;
    const frame = ++this.m_frame;
    camera.updateMatrixWorld();
    const planes = frustumPlanes(
      this.m_viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements, this.m_planes);
    const cx = camera.position.x, cy = camera.position.y, cz = camera.position.z;
    const pos = this.m_positions;
    const levels = this.levels;
    levels.fill(0);
    // The levels' reaches from the avatars in view in the frame before, then counted anew.
    const reaches = crowdReaches(this.m_reach_counts);
    const counts = this.m_reach_counts;
    counts.fill(0);
    this.m_mesh.fit();
    const lists = this.m_mesh.lists;
    const capacity = poses.capacity;
    let posed = 0;
    let drawn = 0;
    for (const a of room.avatars.values()) {
      const slot = poses.slotOf.get(a.id);
      if (slot === undefined) continue;
      const p = 3 * slot;
      const never = poses.posedFrame[slot] < 0;
      const px = poses.pelvis[p], py = poses.pelvis[p + 1], pz = poses.pelvis[p + 2];
      const dx = px - cx, dy = py - cy, dz = pz - cz;
      const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
      const seen = sphereInView(planes, px, py, pz, AVATAR_RADIUS_M);
      const interval = seen ? poseInterval(d) : MAX_POSE_INTERVAL;
      let moved = false;
      if ((never || isPoseDue(frame, slot, interval)) && a.track.poseAt(library, timeS, this.m_pose)) {
        forwardKinematics(this.m_pose, pos, this.m_rotations);
        poses.writePose(slot, pos, this.m_rotations, frame);
        this.pelvis.get(a.id)?.set(pos[0], pos[1], pos[2]);
        this.head.get(a.id)?.set(pos[9], pos[10] + 0.3, pos[11]);
        ++posed;
        moved = true;
      }
      const health = a.health / a.max_health;
      if (a.id === this.selected) {
        this.m_colour.setHSL((a.id * 0.618034) % 1, 0.65, 0.7);
        poses.writeLook(slot, this.m_colour.r, this.m_colour.g, this.m_colour.b, health);
      } else {
        poses.writeLook(slot, this.m_shirts[p], this.m_shirts[p + 1], this.m_shirts[p + 2], health);
      }
      if (!poses.drawn(slot)) continue;
      ++drawn;
      // In view and level by the pelvis as now posed (a new avatar's first pose included); an
      // avatar not posed this frame stands where it was tested above.
      let distance = d;
      if (moved) {
        const qx = poses.pelvis[p], qy = poses.pelvis[p + 1], qz = poses.pelvis[p + 2];
        if (!sphereInView(planes, qx, qy, qz, AVATAR_RADIUS_M)) continue;
        const ex = qx - cx, ey = qy - cy, ez = qz - cz;
        distance = Math.sqrt(ex * ex + ey * ey + ez * ez);
      } else if (!seen) {
        continue;
      }
      ++counts[reachBucket(distance)];
      const level = crowdLevel(distance, reaches);
      const e = 4 * (level * capacity + levels[level]++);
      const t = 4 * (slot * TEXELS_PER_AVATAR + SHIRT_TEXEL);
      lists[e] = slot;
      lists[e + 1] = poses.texels[t];
      lists[e + 2] = poses.texels[t + 1];
      lists[e + 3] = poses.texels[t + 2];
    }
    this.m_mesh.update(levels);
    this.m_labels.update(poses.count);
    this.posed = posed;
    this.drawn = drawn;
    this.reaches = reaches;
    let inView = 0;
    for (let level = 0; level < LEVELS; ++level) inView += levels[level];
    this.inView = inView;
    return drawn;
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
