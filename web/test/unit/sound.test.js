// The page's sound without a browser: which events sound and how loud (src/soundCues.js), and
// the Sound's mute state, its storage and counters over a fake AudioContext (src/sound.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HEARING_M, NEAR_M, distanceGain, endCues, knockoutCues, launchCues, playRoomSounds } from '../../src/soundCues.js';
import { MAX_VOICES, MUTE_KEY, Sound } from '../../src/sound.js';
import { RoomState } from '../../src/room.js';

test('gain falls with distance beyond NEAR_M and is 0 beyond HEARING_M', () => {
  assert.equal(distanceGain(0), 1);
  assert.equal(distanceGain(NEAR_M), 1);
  assert.equal(distanceGain(2 * NEAR_M), 0.5);
  assert.equal(distanceGain(HEARING_M + 1), 0);
  assert.equal(distanceGain(NaN), 0);
});

test('our rockets are always heard; the others\' only near; a hit sounds hit, the other ends explode', () => {
  const far = [0, 0, 500];
  const here = [0, 1, 0];
  assert.deepEqual(launchCues({ position_m: far }, true, here).map((c) => [c.kind, c.gain]), [['launch', 1], ['flight', 1]]);
  assert.deepEqual(launchCues({ position_m: far }, false, here), []);
  assert.deepEqual(launchCues({ position_m: [0, 1, 1] }, false, here).map((c) => c.gain), [0.5, 0.5]);
  const end = (outcome, p) => ({ outcome, position_m: p });
  assert.deepEqual(endCues(end('hit', far), true, here), [{ kind: 'hit', gain: 1 / 3 }]);
  assert.deepEqual(endCues(end('obstacle', [0, 1, 2]), false, here), [{ kind: 'explosion', gain: 1 }]);
  assert.deepEqual(endCues(end('expired', [0, 1, 20]), false, here), [{ kind: 'explosion', gain: 0.25 }]);
  assert.deepEqual(endCues(end('expired', far), false, here), []);
  assert.deepEqual(knockoutCues(true, far, here), [{ kind: 'knockout', gain: 1 }]);
  assert.deepEqual(knockoutCues(false, far, here), []);
});

// A fake Web Audio context: every node connects and schedules, nothing sounds.
function fakeContext(state = 'running') {
  const param = () => ({ value: 0, setValueAtTime() {}, exponentialRampToValueAtTime() {} });
  const node = (extra = {}) => ({
    connect: (n) => n, start() {}, stop() {}, onended: null, gain: param(), frequency: param(), Q: param(), ...extra,
  });
  const ctx = {
    state, currentTime: 0, sampleRate: 8000, destination: node(), started: [],
    createGain: () => node(), createDynamicsCompressor: () => node(), createBiquadFilter: () => node(),
    createOscillator: () => { const n = node(); ctx.started.push(n); return n; },
    createBufferSource: () => { const n = node(); ctx.started.push(n); return n; },
    createBuffer: (channels, length) => ({ getChannelData: () => new Float32Array(length) }),
    resume: async () => { ctx.state = 'running'; },
  };
  return ctx;
}
const memoryStorage = () => {
  const m = new Map();
  return { getItem: (k) => (m.has(k) ? m.get(k) : null), setItem: (k, v) => m.set(k, String(v)) };
};

test('the mute state is remembered in storage and read back by the next page', () => {
  const storage = memoryStorage();
  const first = new Sound({ storage, createContext: () => fakeContext() });
  assert.equal(first.muted, false);
  const told = [];
  first.onChange((m) => told.push(m));
  assert.equal(first.toggleMute(), true);
  assert.equal(storage.getItem(MUTE_KEY), '1');
  assert.deepEqual(told, [true]);
  assert.equal(new Sound({ storage, createContext: () => fakeContext() }).muted, true);
  first.setMuted(false);
  assert.equal(new Sound({ storage, createContext: () => fakeContext() }).muted, false);
});

test('sounds play once a gesture made the context, not while muted, and at most MAX_VOICES at once', () => {
  const ctx = fakeContext();
  const sound = new Sound({ storage: memoryStorage(), createContext: () => ctx });
  assert.equal(sound.play('launch'), false, 'no context before a gesture');
  assert.equal(sound.state, 'locked');
  sound.unlock();
  assert.equal(sound.state, 'running');
  assert.equal(sound.play('explosion', 0.5), true);
  assert.equal(sound.play('nonsense'), false);
  sound.setMuted(true);
  assert.equal(sound.play('hit'), false);
  sound.setMuted(false);
  for (let i = 0; i < MAX_VOICES + 3; ++i) sound.play('hit');
  assert.equal(sound.played, MAX_VOICES);
  assert.deepEqual(sound.skipped, { muted: 1, locked: 1, busy: 4 });
  assert.equal(sound.counts.explosion, 1);
  // A voice that ends frees its place.
  ctx.started.filter((n) => n.onended).forEach((n) => n.onended());
  assert.equal(sound.play('knockout'), true);
});

test('the room\'s launches, ends and knockouts are played, a keyframe\'s rockets are not', () => {
  const sound = new Sound({ storage: memoryStorage(), createContext: () => fakeContext() });
  sound.unlock();
  const room = new RoomState();
  playRoomSounds(room, sound, { player: () => 2, listener: () => [0, 1, 0], avatarPosition: () => [0, 1, 3] });
  const rocket = { rocket: 1, shooter: 2, position_m: [0, 1, 0], velocity_mps: [0, 0, 20], life_ms: 4000 };
  room.applyKeyframe({ time_ms: 0, avatars: [], segments: [], rockets: [{ ...rocket, rocket: 9 }], players: [], scores: [] });
  assert.equal(sound.played, 0);
  room.applyEvents({ time_ms: 100, joined: [], spawned: [], segments: [], launched: [rocket], ended: [], health: [],
    knockouts: [], scores: [], removed: [], left: [] });
  room.applyEvents({ time_ms: 300, joined: [], spawned: [], segments: [], launched: [], health: [], scores: [],
    ended: [{ rocket: 1, outcome: 'hit', position_m: [0, 1, 4], avatar: 0, part: 'chest', damage: 10 }],
    knockouts: [{ avatar: 0, by: 2 }], removed: [], left: [] });
  assert.deepEqual(sound.counts, { launch: 1, flight: 1, explosion: 0, hit: 1, knockout: 1 });
});
