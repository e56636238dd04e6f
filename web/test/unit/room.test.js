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

const keyframe = (over) => ({ time_ms: 2000, avatars: [], segments: [], rockets: [], players: [], ...over });
const spawn = (avatar) => ({ avatar, health: 100 });

test('a split keyframe: part 0 replaces the state, later parts add, the last completes it', () => {
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(9)], segments: [segment(9)] }));
  room.applyKeyframe(keyframe({ avatars: [spawn(0), spawn(1)], segments: [segment(0), segment(1)], part: 0, parts: 3 }));
  assert.deepEqual([...room.avatars.keys()], [0, 1], 'part 0 forgets what came before');
  assert.equal(room.keyframeComplete, false);
  room.applyKeyframe(keyframe({ avatars: [spawn(2)], segments: [segment(2)], part: 1, parts: 3 }));
  assert.equal(room.keyframeComplete, false);
  room.applyKeyframe(keyframe({ avatars: [spawn(3)], segments: [segment(3)], players: [{ player: 4, role: 'shooter', name: 'x' }], part: 2, parts: 3 }));
  assert.equal(room.keyframeComplete, true);
  assert.deepEqual([...room.avatars.keys()], [0, 1, 2, 3]);
  assert.deepEqual([...room.players.keys()], [4]);
  for (const a of room.avatars.values()) assert.equal(a.track.size, 1);
  // A whole keyframe is complete at once and replaces everything.
  room.applyKeyframe(keyframe({ avatars: [spawn(5)], segments: [segment(5)] }));
  assert.equal(room.keyframeComplete, true);
  assert.deepEqual([...room.avatars.keys()], [5]);
});

test('a keyframe part out of order is refused, naming the part that was due', () => {
  const room = new RoomState();
  assert.throws(() => room.applyKeyframe(keyframe({ part: 1, parts: 2 })), /keyframe part 1 where part 0 was due/);
  room.applyKeyframe(keyframe({ avatars: [spawn(0)], part: 0, parts: 3 }));
  assert.throws(() => room.applyKeyframe(keyframe({ part: 2, parts: 3 })), /part 1 was due/);
  // A new part 0 starts over.
  room.applyKeyframe(keyframe({ avatars: [spawn(1)], part: 0, parts: 2 }));
  room.applyKeyframe(keyframe({ avatars: [spawn(2)], part: 1, parts: 2 }));
  assert.deepEqual([...room.avatars.keys()], [1, 2]);
  assert.equal(room.keyframeComplete, true);
});
