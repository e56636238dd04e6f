// The three views: first person (shooter), third person behind an avatar (pilot), orbit with
// follow (spectator). Angles use the protocol's convention: yaw 0 faces +Z, positive turns left;
// forward = (cos pitch sin yaw, sin pitch, cos pitch cos yaw).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const LOOK_RAD_PER_PX = 0.0025;
const MAX_PITCH_RAD = 1.45;
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));

/** Settings of the first-person view. */
export const FIRST_PERSON = Object.freeze({ speed_mps: 5, eye_height_m: 1.7 });

/** The shooter's eye: WASD moves on the ground, the mouse looks. */
export class FirstPersonCamera {
  constructor(camera) {
    this.m_camera = camera;
    this.m_target = new THREE.Vector3();
    this.m_mouse = { dx: 0, dy: 0 };
    /** Eye position (metres). */
    this.position = new THREE.Vector3(0, FIRST_PERSON.eye_height_m, 0);
    /** View yaw and pitch (radians). */
    this.yaw = 0;
    this.pitch = 0;
    /** Field bounds {min: [x, z], max: [x, z]} the eye stays within. */
    this.bounds = null;
  }

  /** Puts the eye at a scene camera spot {position, look_at}. */
  place(spot) {
    this.position.set(spot.position[0], spot.position[1], spot.position[2]);
    const dx = spot.look_at[0] - spot.position[0];
    const dy = spot.look_at[1] - spot.position[1];
    const dz = spot.look_at[2] - spot.position[2];
    this.yaw = Math.atan2(dx, dz);
    this.pitch = Math.atan2(dy, Math.hypot(dx, dz));
    this.apply();
  }

  /** The unit view direction into out (a Vector3). */
  direction(out) {
    const c = Math.cos(this.pitch);
    return out.set(c * Math.sin(this.yaw), Math.sin(this.pitch), c * Math.cos(this.yaw));
  }

  /** Advances by dtS seconds of input; returns true if the eye moved or turned. */
  update(dtS, input) {
    input.take(this.m_mouse);
    let changed = this.m_mouse.dx !== 0 || this.m_mouse.dy !== 0;
    this.yaw -= this.m_mouse.dx * LOOK_RAD_PER_PX;
    if (this.yaw > Math.PI) this.yaw -= 2 * Math.PI;
    if (this.yaw < -Math.PI) this.yaw += 2 * Math.PI;
    this.pitch = clamp(this.pitch - this.m_mouse.dy * LOOK_RAD_PER_PX, -MAX_PITCH_RAD, MAX_PITCH_RAD);
    const f = (input.isHeld('forward') ? 1 : 0) - (input.isHeld('back') ? 1 : 0);
    const l = (input.isHeld('left') ? 1 : 0) - (input.isHeld('right') ? 1 : 0);
    if (f !== 0 || l !== 0) {
      const step = (FIRST_PERSON.speed_mps * dtS) / Math.hypot(f, l);
      const s = Math.sin(this.yaw);
      const c = Math.cos(this.yaw);
      this.position.x += step * (f * s + l * c);
      this.position.z += step * (f * c - l * s);
      if (this.bounds) {
        this.position.x = clamp(this.position.x, this.bounds.min[0], this.bounds.max[0]);
        this.position.z = clamp(this.position.z, this.bounds.min[1], this.bounds.max[1]);
      }
      changed = true;
    }
    this.apply();
    return changed;
  }

  apply() {
    this.m_camera.position.copy(this.position);
    this.m_camera.lookAt(this.direction(this.m_target).add(this.position));
  }
}

/** The pilot's view: behind the avatar, the mouse (drag) turns the view around it. */
export class ThirdPersonCamera {
  constructor(camera) {
    this.m_camera = camera;
    this.m_mouse = { dx: 0, dy: 0 };
    this.m_look = new THREE.Vector3();
    this.m_smoothed = new THREE.Vector3();
    this.m_started = false;
    /** The view yaw sent with every command (radians). */
    this.yaw = 0;
    /** Distance behind and height above the avatar (metres). */
    this.distance_m = 5;
    this.height_m = 2.6;
  }

  /** Follows `target` (the avatar's pelvis, a Vector3); returns true if the view yaw changed. */
  update(dtS, input, target) {
    input.take(this.m_mouse);
    const turned = this.m_mouse.dx !== 0;
    this.yaw -= this.m_mouse.dx * LOOK_RAD_PER_PX;
    if (this.yaw > Math.PI) this.yaw -= 2 * Math.PI;
    if (this.yaw < -Math.PI) this.yaw += 2 * Math.PI;
    if (target) {
      if (!this.m_started) {
        this.m_smoothed.copy(target);
        this.m_started = true;
      }
      this.m_smoothed.lerp(target, Math.min(1, dtS * 6));
      const s = Math.sin(this.yaw);
      const c = Math.cos(this.yaw);
      this.m_camera.position.set(this.m_smoothed.x - s * this.distance_m, this.m_smoothed.y + this.height_m - 0.95,
        this.m_smoothed.z - c * this.distance_m);
      this.m_look.set(this.m_smoothed.x + s * 2, this.m_smoothed.y + 0.2, this.m_smoothed.z + c * 2);
      this.m_camera.lookAt(this.m_look);
    }
    return turned;
  }
}

/** The spectator's orbit camera; follows an avatar when one is chosen. */
export class OrbitCamera {
  constructor(camera, element) {
    this.m_camera = camera;
    this.m_controls = new OrbitControls(camera, element);
    this.m_controls.enableDamping = true;
    this.m_controls.maxPolarAngle = Math.PI * 0.48;
    this.m_last = new THREE.Vector3();
    this.m_delta = new THREE.Vector3();
    this.m_following = false;
  }

  /** Starts above a scene camera spot, looking at its target. */
  place(spot) {
    this.m_camera.position.set(spot.position[0], Math.max(spot.position[1], 8), spot.position[2]);
    this.m_controls.target.set(spot.look_at[0], spot.look_at[1], spot.look_at[2]);
    this.m_controls.update();
  }

  /** Follows `target` (a Vector3, or null to stop), keeping the camera's offset to it. */
  update(target) {
    if (target) {
      if (!this.m_following) {
        this.m_delta.copy(this.m_camera.position).sub(this.m_controls.target);
        if (this.m_delta.length() > 12) this.m_delta.setLength(8);
        this.m_controls.target.copy(target);
        this.m_camera.position.copy(target).add(this.m_delta);
        this.m_following = true;
      } else {
        this.m_delta.copy(target).sub(this.m_last);
        this.m_controls.target.add(this.m_delta);
        this.m_camera.position.add(this.m_delta);
      }
      this.m_last.copy(target);
    } else {
      this.m_following = false;
    }
    this.m_controls.update();
  }
}
