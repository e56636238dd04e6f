// The game in the room state (src/room.js, protocol 4): a spawn of a held avatar starts it over,
// knockouts until the respawn, scores as totals, a round that resets them, and keyframes' scores
// and round.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { RoomState } from '../../src/room.js';

const events = (over) => ({
  time_ms: 1000, joined: [], spawned: [], segments: [], launched: [], ended: [], health: [], knockouts: [],
  scores: [], removed: [], left: [], ...over,
});
const keyframe = (over) => ({ time_ms: 2000, avatars: [], segments: [], rockets: [], players: [], scores: [], ...over });
const segment = (avatar, clip, offsetMs, x = 0) => ({ avatar, clip, start_offset_ms: offsetMs, x_m: x, z_m: 0, yaw_rad: 0 });
const score = (player, shots, hits, knockouts) => ({ player, shots, hits, knockouts });
const heard = (room, type) => {
  const seen = [];
  room.addEventListener(type, (e) => seen.push(e.detail ?? null));
  return seen;
};
// A library of clips 1 (walk) and 50 (a knockout clip): what the room state reads of one.
const library = { clips: new Map([[1, { id: 1, knockout: false }], [50, { id: 50, knockout: true }]]) };

test('a spawn of an avatar the page holds drops its segments: it starts over, nothing blends from before', () => {
  const room = new RoomState();
  const respawns = heard(room, 'respawn');
  room.applyEvents(events({ spawned: [{ avatar: 1, health: 100 }], segments: [segment(1, 1, 0)] }));
  room.applyEvents(events({ time_ms: 1500, segments: [segment(1, 1, 0), segment(1, 1, 600), segment(1, 1, 1200)] }));
  assert.equal(room.avatars.get(1).track.size, 4);
  assert.deepEqual(respawns, [], 'a first spawn is no respawn');
  // The respawn, at 3 s, elsewhere: its segment is the only one held.
  room.applyEvents(events({ time_ms: 3000, spawned: [{ avatar: 1, health: 100 }], segments: [segment(1, 13, 0, 8)] }));
  const track = room.avatars.get(1).track;
  assert.equal(track.size, 1);
  assert.equal(track.segment(0).clip, 13);
  assert.equal(track.segment(0).start_time_s, 3);
  assert.equal(track.segment(0).x_m, 8);
  assert.deepEqual(respawns, [{ avatar: 1, time_s: 3 }]);
  // Without the rule, the add rule would have kept the segment that started at 1.5 s to blend from.
  const kept = new RoomState();
  kept.applyEvents(events({ spawned: [{ avatar: 1, health: 100 }], segments: [segment(1, 1, 500)] }));
  kept.applyEvents(events({ time_ms: 3000, segments: [segment(1, 13, 0, 8)] }));
  assert.equal(kept.avatars.get(1).track.size, 2, 'a segment alone (no spawn) follows what is held');
});

test('a knockout marks the avatar until it spawns again, and is announced with who fired', () => {
  const room = new RoomState();
  const knockouts = heard(room, 'knockout');
  room.applyEvents(events({ spawned: [{ avatar: 4, health: 10 }, { avatar: 5, health: 10 }], segments: [segment(4, 1, 0), segment(5, 1, 0)] }));
  // The tick of the knockout: the collapse segment, the hit's end, the health, the ko.
  room.applyEvents(events({
    time_ms: 61000, segments: [segment(4, 50, 0)],
    ended: [{ rocket: 77, outcome: 'hit', position_m: [1, 1, 1], avatar: 4, part: 'chest', damage: 10 }],
    health: [{ avatar: 4, health: 0 }], knockouts: [{ avatar: 4, by: 3 }], scores: [score(3, 12, 10, 1)],
  }));
  assert.equal(room.avatars.get(4).knocked_out, true);
  assert.equal(room.avatars.get(5).knocked_out, false);
  assert.deepEqual(knockouts, [{ avatar: 4, by: 3, time_s: 61 }]);
  assert.equal(room.avatars.get(4).track.segment(room.avatars.get(4).track.size - 1).clip, 50);
  room.applyEvents(events({ time_ms: 62000, segments: [segment(4, 50, 0)] }));
  assert.equal(room.avatars.get(4).knocked_out, true, 'it lies until its respawn');
  room.applyEvents(events({ time_ms: 66000, spawned: [{ avatar: 4, health: 10 }], segments: [segment(4, 13, 0)] }));
  assert.equal(room.avatars.get(4).knocked_out, false);
  assert.equal(room.avatars.get(4).health, 10);
});

test('scores are totals per player; a message with a round resets every score before its own apply', () => {
  const room = new RoomState();
  const rounds = heard(room, 'round');
  let changed = 0;
  room.addEventListener('scores', () => ++changed);
  room.applyEvents(events({ scores: [score(1, 3, 1, 0), score(2, 5, 2, 1)] }));
  room.applyEvents(events({ scores: [score(1, 4, 2, 1)] }));
  assert.deepEqual(room.scores.get(1), score(1, 4, 2, 1), 'totals, not increments');
  assert.deepEqual(room.scores.get(2), score(2, 5, 2, 1));
  assert.equal(changed, 2);
  room.applyEvents(events({ health: [{ avatar: 0, health: 5 }] }));
  assert.equal(changed, 2, 'a message without scores changes none');
  // Round 2 begins: player 2's score is gone, player 1's is the one of the message.
  room.applyEvents(events({ time_ms: 30000, round: 2, round_end_ms: 60000, scores: [score(1, 1, 0, 0)] }));
  assert.deepEqual([...room.scores.values()], [score(1, 1, 0, 0)]);
  assert.deepEqual(room.round, { round: 2, end_ms: 60000, start_ms: 30000 });
  assert.deepEqual(rounds, [{ round: 2, end_ms: 60000, start_ms: 30000 }]);
  // A round with no score in its message: every score is zero (none held).
  room.applyEvents(events({ time_ms: 60000, round: 3, round_end_ms: 90000 }));
  assert.equal(room.scores.size, 0);
  assert.equal(changed, 4);
});

test('a player who leaves loses its score', () => {
  const room = new RoomState();
  room.applyEvents(events({ joined: [{ player: 1, role: 'shooter', name: 'a' }, { player: 2, role: 'bot', name: 'b' }] }));
  room.applyEvents(events({ scores: [score(1, 3, 1, 0), score(2, 5, 2, 1)] }));
  room.applyEvents(events({ left: [2] }));
  assert.deepEqual([...room.scores.keys()], [1]);
});

test('a keyframe gives the round\'s scores and the round playing; part 0 replaces them, later parts add', () => {
  const room = new RoomState();
  room.applyEvents(events({ scores: [score(9, 1, 1, 1)], round: 1, round_end_ms: 5000 }));
  room.applyKeyframe(keyframe({ scores: [score(1, 2, 1, 0)], round: 4, round_end_ms: 120000, part: 0, parts: 2 }));
  assert.deepEqual([...room.scores.keys()], [1]);
  room.applyKeyframe(keyframe({ scores: [score(2, 6, 3, 2)], part: 1, parts: 2 }));
  assert.deepEqual([...room.scores.keys()], [1, 2]);
  assert.deepEqual(room.round, { round: 4, end_ms: 120000 }, 'the round comes with part 0 only');
  // A room without rounds (or a server before version 4): no round.
  room.applyKeyframe(keyframe({}));
  assert.equal(room.round, null);
  assert.equal(room.scores.size, 0);
});

test('a keyframe\'s avatar at 0 health is knocked out if it plays a knockout clip (checked once the library is known)', () => {
  const room = new RoomState();
  room.applyKeyframe(keyframe({
    avatars: [{ avatar: 1, health: 0 }, { avatar: 2, health: 0 }, { avatar: 3, health: 50 }],
    segments: [segment(1, 50, -500), segment(2, 1, -500), segment(3, 1, -500)],
  }));
  assert.deepEqual([1, 2, 3].map((id) => room.avatars.get(id).knocked_out), [true, true, false],
    'before the library, 0 health is a knockout');
  room.setLibrary(library);
  assert.deepEqual([1, 2, 3].map((id) => room.avatars.get(id).knocked_out), [true, false, false],
    'avatar 2 walks on at 0 health: its room has no knockouts');
  // With the library known, a keyframe is checked at once.
  room.applyKeyframe(keyframe({ avatars: [{ avatar: 2, health: 0 }], segments: [segment(2, 1, -100)] }));
  assert.equal(room.avatars.get(2).knocked_out, false);
});

test('the rockets a keyframe names are announced as in flight, not as launches', () => {
  const room = new RoomState();
  const launches = heard(room, 'launch');
  const rocket = { rocket: 5, shooter: 0, position_m: [0, 1, 0], velocity_mps: [0, 0, 20], life_ms: 4000 };
  room.applyKeyframe(keyframe({ rockets: [rocket] }));
  room.applyEvents(events({ time_ms: 2100, launched: [{ ...rocket, rocket: 6 }] }));
  assert.deepEqual(launches.map((l) => [l.rocket.id, l.keyframe]), [[5, true], [6, false]]);
});
