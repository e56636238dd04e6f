// The room state (src/room.js): which events messages announce a change of the avatar set.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { RoomState } from '../../src/room.js';

const events = (over) => ({
  time_ms: 1000, joined: [], spawned: [], segments: [], launched: [], ended: [], health: [], removed: [], left: [], ...over,
});
const segment = (avatar) => ({ avatar, clip: 1, start_offset_ms: 0, x_m: 0, z_m: 0, yaw_rad: 0 });

test('segments of an avatar the page has not seen spawn add it and announce the set', () => {
  const room = new RoomState();
  let announced = 0;
  room.addEventListener('avatars', () => ++announced);
  room.applyEvents(events({ spawned: [{ avatar: 1, health: 100 }], segments: [segment(1)] }));
  assert.equal(announced, 1);
  room.applyEvents(events({ segments: [segment(1)] }));
  assert.equal(announced, 1, 'a known avatar\'s segment changes no set');
  room.applyEvents(events({ segments: [segment(1), segment(2)] }));
  assert.equal(announced, 2);
  assert.deepEqual([...room.avatars.keys()], [1, 2]);
  assert.equal(room.avatars.get(2).track.size, 1);
});
