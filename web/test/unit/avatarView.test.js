// The avatar view (src/scene.js, AvatarView) in node, rendering aside: an avatar that spawns
// again is posed at its new place in the next frame, whatever its pose interval, and is not
// drawn where it was.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';

// The labels' glyph atlas draws on a canvas: a stub that draws nothing.
globalThis.document ??= {
  createElement: () => ({
    width: 0,
    height: 0,
    getContext: () => ({ strokeText() {}, fillText() {} }),
  }),
};
const { AvatarView } = await import('../../src/scene.js');
const { RoomState } = await import('../../src/room.js');
const { MotionLibrary } = await import('../../src/motion.js');

const library = new MotionLibrary(
  JSON.parse(readFileSync(new URL('../../../scenarios/motions/default.json', import.meta.url), 'utf8')));
const STAND = 13;
const events = (over) => ({
  time_ms: 1000, joined: [], spawned: [], segments: [], launched: [], ended: [], health: [], removed: [], left: [], ...over,
});
const standAt = (avatar, x, z, startMs = 0) => ({ avatar, clip: STAND, start_offset_ms: startMs, x_m: x, z_m: z, yaw_rad: 0 });

function viewOf(room) {
  const view = new AvatarView(new THREE.Scene());
  const camera = new THREE.PerspectiveCamera(70, 640 / 360, 0.05, 500);
  camera.position.set(0, 1.7, 0);
  camera.lookAt(0, 1, -30);
  view.sync(room);
  return { view, camera };
}

for (const how of ['respawns (a spawn of an avatar held)', 'leaves the interest and comes back']) {
  test(`an avatar that ${how} is posed at its new place in the next frame`, () => {
    const room = new RoomState();
    room.applyEvents(events({ time_ms: 0, spawned: [{ avatar: 3, health: 100 }], segments: [standAt(3, 0, -30)] }));
    const { view, camera } = viewOf(room);
    view.update(room, library, 0.1, camera);  // never posed: posed at once
    assert.ok(Math.abs(view.pelvis.get(3).z + 30) < 0.5);
    // 30 m off, it is posed every 4th frame (poseRate.js): frames 2 and 3 keep its pose.
    view.update(room, library, 0.12, camera);
    if (how.startsWith('leaves')) {
      room.applyEvents(events({ time_ms: 150, far: [3] }));
      room.applyEvents(events({ time_ms: 200, spawned: [{ avatar: 3, health: 100 }], segments: [standAt(3, 8, -25)] }));
    } else {
      room.applyEvents(events({ time_ms: 200, spawned: [{ avatar: 3, health: 100 }], segments: [standAt(3, 8, -25)] }));
    }
    view.sync(room);
    view.update(room, library, 0.25, camera);
    assert.equal(view.posed, 1, 'posed in this frame, not at its interval');
    const p = view.pelvis.get(3);
    assert.ok(Math.abs(p.x - 8) < 0.5 && Math.abs(p.z + 25) < 0.5, `at (${p.x}, ${p.z})`);
  });
}

test('an avatar that neither spawned again nor left keeps its pose between its poses', () => {
  const room = new RoomState();
  room.applyEvents(events({ time_ms: 0, spawned: [{ avatar: 3, health: 100 }], segments: [standAt(3, 0, -30)] }));
  const { view, camera } = viewOf(room);
  view.update(room, library, 0.1, camera);
  view.sync(room);  // a sync with nothing new (another avatar's change, say)
  view.update(room, library, 0.12, camera);
  assert.equal(view.posed, 0);
});
