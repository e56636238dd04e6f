// Rockets with trails and explosions, drawn from the room's rockets at the room time. Fixed
// pools sized once: nothing is allocated per frame or per rocket.

import * as THREE from 'three';
import { RoomState } from './room.js';

/** Rockets drawn at once (more are skipped). */
export const MAX_ROCKETS = 256;
/** Explosions alive at once (the oldest is reused). */
export const MAX_EXPLOSIONS = 32;
const TRAIL_S = 0.25;        // trail length, in seconds of flight
const EXPLOSION_S = 0.6;     // explosion life
const EXPLOSION_RADIUS_M = 1.2;

/** The rockets in flight and their explosions. */
export class RocketView {
  constructor(scene, room) {
    this.m_room = room;
    this.m_heads = new THREE.InstancedMesh(new THREE.SphereGeometry(0.12, 8, 6),
      new THREE.MeshBasicMaterial({ color: 0xffffff }), MAX_ROCKETS);
    this.m_heads.frustumCulled = false;
    this.m_heads.setColorAt(0, new THREE.Color(0xffffff));
    this.m_trailPositions = new Float32Array(MAX_ROCKETS * 2 * 3);
    this.m_trailColours = new Float32Array(MAX_ROCKETS * 2 * 3);
    const trail = new THREE.BufferGeometry();
    trail.setAttribute('position', new THREE.BufferAttribute(this.m_trailPositions, 3).setUsage(THREE.DynamicDrawUsage));
    trail.setAttribute('color', new THREE.BufferAttribute(this.m_trailColours, 3).setUsage(THREE.DynamicDrawUsage));
    this.m_trails = new THREE.LineSegments(trail, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.m_trails.frustumCulled = false;
    scene.add(this.m_heads, this.m_trails);
    this.m_explosions = [];
    for (let i = 0; i < MAX_EXPLOSIONS; ++i) {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(1, 12, 8),
        new THREE.MeshBasicMaterial({ color: 0xffaa33, transparent: true, opacity: 0.8, depthWrite: false }));
      mesh.visible = false;
      scene.add(mesh);
      this.m_explosions.push({ mesh, start_s: -1 });
    }
    this.m_nextExplosion = 0;
    this.m_p = [0, 0, 0];
    this.m_matrix = new THREE.Matrix4();
    this.m_colour = new THREE.Color();
    /** Your player id: your rockets are drawn yellow, others red. */
    this.player = 0;
    /** Rockets drawn in the last frame. */
    this.drawn = 0;
    room.addEventListener('end', (e) => this.explode(e.detail.end, e.detail.time_s));
  }

  explode(end, timeS) {
    const slot = this.m_explosions[this.m_nextExplosion];
    this.m_nextExplosion = (this.m_nextExplosion + 1) % MAX_EXPLOSIONS;
    slot.start_s = timeS;
    slot.hit = end.outcome === 'hit';
    slot.mesh.position.set(end.position_m[0], end.position_m[1], end.position_m[2]);
    slot.mesh.material.color.set(slot.hit ? 0xff3311 : end.outcome === 'obstacle' ? 0xffaa33 : 0xcccccc);
    slot.mesh.visible = end.outcome !== 'expired';
  }

  /** Moves rockets, trails and explosions to room time timeS. */
  update(timeS) {
    let n = 0;
    const p = this.m_p;
    for (const rocket of this.m_room.rockets.values()) {
      if (n >= MAX_ROCKETS) break;
      if (timeS > rocket.time_s + rocket.life_s + 0.5) continue;  // its end is overdue
      RoomState.rocketPosition(rocket, timeS, p);
      this.m_matrix.makeTranslation(p[0], p[1], p[2]);
      this.m_heads.setMatrixAt(n, this.m_matrix);
      const mine = rocket.shooter !== 0 && rocket.shooter === this.player;
      this.m_colour.set(mine ? 0xffee33 : rocket.shooter === 0 ? 0xff4422 : 0xff66cc);
      this.m_heads.setColorAt(n, this.m_colour);
      const back = Math.min(TRAIL_S, Math.max(0, timeS - rocket.time_s));
      const o = 6 * n;
      this.m_trailPositions[o] = p[0];
      this.m_trailPositions[o + 1] = p[1];
      this.m_trailPositions[o + 2] = p[2];
      this.m_trailPositions[o + 3] = p[0] - rocket.velocity_mps[0] * back;
      this.m_trailPositions[o + 4] = p[1] - rocket.velocity_mps[1] * back;
      this.m_trailPositions[o + 5] = p[2] - rocket.velocity_mps[2] * back;
      this.m_trailColours[o] = this.m_colour.r;
      this.m_trailColours[o + 1] = this.m_colour.g;
      this.m_trailColours[o + 2] = this.m_colour.b;
      this.m_trailColours[o + 3] = 0.3;
      this.m_trailColours[o + 4] = 0.3;
      this.m_trailColours[o + 5] = 0.3;
      ++n;
    }
    this.drawn = n;
    this.m_heads.count = n;
    this.m_heads.instanceMatrix.needsUpdate = true;
    if (this.m_heads.instanceColor) this.m_heads.instanceColor.needsUpdate = true;
    this.m_trails.geometry.setDrawRange(0, 2 * n);
    this.m_trails.geometry.attributes.position.needsUpdate = true;
    this.m_trails.geometry.attributes.color.needsUpdate = true;
    for (const slot of this.m_explosions) {
      if (!slot.mesh.visible) continue;
      const age = timeS - slot.start_s;
      if (age < 0 || age > EXPLOSION_S) {
        slot.mesh.visible = age < 0 && age > -1;
        continue;
      }
      const u = age / EXPLOSION_S;
      slot.mesh.scale.setScalar(0.2 + EXPLOSION_RADIUS_M * u);
      slot.mesh.material.opacity = 0.85 * (1 - u);
    }
  }
}
