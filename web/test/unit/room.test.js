// The room state (src/room.js): which events messages announce a change of the avatar set,
// split keyframes, continuation frames (protocol 3), rocket event frames (protocol 5) and the
// avatars gone beyond the page's interest (`far`, protocol 6).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { RoomState } from '../../src/room.js';
import { MotionLibrary, composePlacement } from '../../src/motion.js';
import { decodeServerMessage } from '../../../protocol/js/codec.js';
import { decodeContinuations, encodeContinuations } from '../../../protocol/js/continuationCodec.js';
import { decodeRocketEvents, encodeRocketEvents } from '../../../protocol/js/rocketCodec.js';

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

const library = new MotionLibrary(
  JSON.parse(readFileSync(new URL('../../../scenarios/motions/default.json', import.meta.url), 'utf8')), 'default.json');

// A continuation frame as the page receives it: encoded, then decoded by the protocol's codec.
const continuationFrame = (timeMs, continuations) => {
  const result = decodeContinuations(encodeContinuations({ time_ms: timeMs, continuations }).buffer);
  assert.equal(result.ok, true, JSON.stringify(result.error));
  return result.value;
};
// Where the segment after avatar 1's first one (clip 1 at 1 s, at the origin) starts, in ms.
const endOfFirstMs = () => Math.round((1 + library.advanceSeconds(1)) * 1000);

test('a continuation frame goes on with each avatar\'s segments; an unknown avatar is a lost stream', () => {
  const room = new RoomState();
  room.setLibrary(library);
  const lost = [];
  room.addEventListener('stream_lost', (e) => lost.push(e.detail));
  room.applyEvents(events({ spawned: [spawn(1), spawn(2)], segments: [segment(1), segment(2)] }));
  const tickMs = endOfFirstMs() - 20;
  room.applyContinuations(continuationFrame(tickMs, [
    { avatar: 1, clip: 2, start_offset_ms: 20 },
    { avatar: 2, clip: 3, start_offset_ms: 35 },  // no segment of avatar 2 ends there
    { avatar: 7, clip: 2, start_offset_ms: 20 },  // not in the room
  ]));
  const track = room.avatars.get(1).track;
  assert.equal(track.size, 2);
  const next = track.segment(1);
  const at = composePlacement(0, 0, 0, library.clips.get(1).successor, [0, 0, 0]);
  assert.deepEqual({ ...next }, {
    clip: 2, start_time_s: 1 + library.advanceSeconds(1), x_m: at[0], z_m: at[1], yaw_rad: at[2], blend_frames: undefined,
  });
  assert.equal(room.avatars.get(2).track.size, 1, 'a refused continuation changes nothing');
  assert.equal(room.continued, 1);
  assert.deepEqual(lost.map((l) => l.avatar), [2, 7]);
  assert.ok(lost.every((l) => typeof l.message === 'string' && l.message.includes(`avatar ${l.avatar}`)));
  assert.deepEqual([...room.avatars.keys()], [1, 2], 'a continuation adds no avatar');
});

test('a continuation frame before the library waits, with the messages after it, until the library comes', () => {
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(1)], segments: [segment(1)] }));
  const tickMs = endOfFirstMs();
  room.applyContinuations(continuationFrame(tickMs, [{ avatar: 1, clip: 2, start_offset_ms: 0 }]));
  // The tick's events (a second avatar) and a later tuple for avatar 1 wait behind it.
  room.applyEvents(events({ time_ms: tickMs, spawned: [spawn(3)], segments: [segment(3)] }));
  room.applyEvents(events({ time_ms: tickMs + 40, segments: [{ ...segment(1), clip: 13, start_offset_ms: 460 }] }));
  assert.equal(room.avatars.get(1).track.size, 1);
  assert.equal(room.avatars.has(3), false);
  room.setLibrary(library);
  assert.deepEqual([0, 1, 2].map((i) => room.avatars.get(1).track.segment(i)?.clip), [1, 2, 13]);
  assert.equal(room.avatars.has(3), true);
  assert.equal(room.time_s, (tickMs + 40) / 1000);
  // A keyframe replaces what waited: nothing of it is applied later.
  const later = new RoomState();
  later.applyEvents(events({ spawned: [spawn(1)], segments: [segment(1)] }));
  later.applyContinuations(continuationFrame(tickMs, [{ avatar: 1, clip: 2, start_offset_ms: 0 }]));
  later.applyEvents(events({ spawned: [spawn(4)], segments: [segment(4)] }));
  later.applyKeyframe(keyframe({ avatars: [spawn(5)], segments: [segment(5)] }));
  later.setLibrary(library);
  assert.deepEqual([...later.avatars.keys()], [5]);
});

// Protocol 5: a tick's rocket event frame comes before its events, and the page takes it as an
// events message of its records (src/net.js). Its end and health records may name an avatar
// spawned in that tick, which the page does not hold yet: they apply to no avatar.
test('a rocket event frame before its tick\'s spawn: an end and a health record of an avatar not held change nothing', () => {
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(7)], segments: [segment(7)] }));
  const ends = [];
  const healths = [];
  room.addEventListener('end', (e) => ends.push(e.detail));
  room.addEventListener('health', (e) => healths.push(e.detail));
  const decoded = decodeRocketEvents(encodeRocketEvents({
    time_ms: 2000,
    launched: [{ rocket: 5, shooter: 2, position_m: [0, 1, 0], velocity_mps: [0, 0, 20], life_ms: 3000 }],
    ended: [
      { rocket: 3, outcome: 'hit', position_m: [0, 1, 4], avatar: 7, part: 'chest', damage: 10 },
      { rocket: 4, outcome: 'hit', position_m: [9, 1, 9], avatar: 8, part: 'head', damage: 20 },
    ],
    health: [{ avatar: 7, health: 90 }, { avatar: 8, health: 80 }],
  }));
  assert.equal(decoded.ok, true, JSON.stringify(decoded.error));
  const { launched, ended, health } = decoded.value;
  room.applyEvents(events({ time_ms: 2000, launched, ended, health }));
  assert.deepEqual([...room.avatars.keys()], [7], 'an end or a health record adds no avatar');
  assert.equal(room.avatars.get(7).health, 90);
  assert.deepEqual(ends.map((e) => [e.end.avatar, e.rocket]), [[7, null], [8, null]]);
  assert.deepEqual(healths.map((h) => h.avatar), [7, 8]);
  assert.deepEqual([...room.rockets.keys()], [5]);
  // The tick's events then spawn avatar 8: its health is the spawn's, as after the tick.
  room.applyEvents(events({ time_ms: 2000, spawned: [{ avatar: 8, health: 100 }], segments: [segment(8)] }));
  assert.equal(room.avatars.get(8).health, 100);
});

// Protocol 6: an avatar that leaves the page's interest is listed in `far`, and the page drops
// it as if removed; when it comes back, its spawn (and segments) make it a new avatar.
test('far drops an avatar as removed does; a later spawn of its id brings it back fresh', () => {
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(12), spawn(40)], segments: [segment(12), segment(40)] }));
  room.applyEvents(events({
    time_ms: 1500, segments: [{ ...segment(12), clip: 2 }], health: [{ avatar: 12, health: 0 }],
    knockouts: [{ avatar: 12, by: 3 }],
  }));
  const before = room.avatars.get(12);
  assert.equal(before.track.size, 2);
  assert.equal(before.knocked_out, true);
  let announced = 0;
  const respawns = [];
  room.addEventListener('avatars', () => ++announced);
  room.addEventListener('respawn', (e) => respawns.push(e.detail.avatar));
  room.applyEvents(events({ time_ms: 2000, far: [12] }));
  assert.deepEqual([...room.avatars.keys()], [40]);
  assert.equal(announced, 1, 'the set changed');
  room.applyEvents(events({ time_ms: 3000, spawned: [{ avatar: 12, health: 80 }], segments: [{ ...segment(12), x_m: 5 }] }));
  const again = room.avatars.get(12);
  assert.notEqual(again, before, 'a new avatar, not the one dropped');
  assert.equal(again.track.size, 1, 'only the new spawn\'s segment');
  assert.equal(again.track.segment(0).x_m, 5);
  assert.equal(again.track.segment(0).start_time_s, 3);
  assert.equal(again.health, 80);
  assert.equal(again.knocked_out, false);
  assert.deepEqual(respawns, [], 'not a respawn: the page did not hold it');
  assert.equal(announced, 2);
});

test('the version 6 vector applies: its far avatars go, its spawn comes with its segment', () => {
  const vector = JSON.parse(readFileSync(new URL('../../../protocol/vectors/server.json', import.meta.url), 'utf8'))
    .find((v) => v.name === 'an avatar goes beyond the client\'s interest, another comes into it (version 6)');
  const decoded = decodeServerMessage(vector.encoded);
  assert.equal(decoded.ok, true, JSON.stringify(decoded.error));
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(5), spawn(12), spawn(40)], segments: [segment(5), segment(12), segment(40)] }));
  room.applyEvents(decoded.message);
  assert.deepEqual([...room.avatars.keys()].sort((a, b) => a - b), [5, 31]);
  assert.equal(room.avatars.get(31).track.size, 1);
  assert.equal(room.avatars.get(31).health, 100);
});

test('a far naming an avatar the page does not hold is ignored', () => {
  const room = new RoomState();
  room.applyEvents(events({ spawned: [spawn(7)], segments: [segment(7)] }));
  let announced = 0;
  room.addEventListener('avatars', () => ++announced);
  room.applyEvents(events({ time_ms: 2000, far: [8, 65535] }));
  assert.deepEqual([...room.avatars.keys()], [7]);
  assert.equal(room.avatars.get(7).track.size, 1);
  assert.equal(announced, 0, 'nothing changed, nothing announced');
});
