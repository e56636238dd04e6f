// The connection's clock estimate, reconnection backoff and the routing of binary frames
// (src/net.js) without a network.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { encodeContinuations } from '../../../protocol/js/continuationCodec.js';
import { decodeServerMessage, negotiateVersion } from '../../../protocol/js/codec.js';
import { encodeRocketEvents } from '../../../protocol/js/rocketCodec.js';

// net.js imports the codec by the path the server serves it at; give node that path.
import { register } from 'node:module';
register('./protocolPath.mjs', import.meta.url);
const { BACKOFF, Connection, PAGE_VERSIONS, ServerClock, backoffSeconds } = await import('../../src/net.js');

test('the clock offset is taken from the pong of the shortest round trip', () => {
  const clock = new ServerClock();
  clock.seed(5000, 100);
  assert.equal(clock.serverMs(200), 5100);
  clock.pong(1000, 1080, 6000);  // rtt 80: offset 6000 - 1040 = 4960
  assert.equal(clock.offset_ms, 4960);
  clock.pong(2000, 2010, 6990);  // rtt 10: offset 6990 - 2005 = 4985
  assert.equal(clock.offset_ms, 4985);
  clock.pong(3000, 3200, 9000);  // a slow one does not win
  assert.equal(clock.offset_ms, 4985);
  assert.equal(clock.rtt_ms, 200);
});

test('reconnection waits double from the first delay up to the cap, jitter within bounds', () => {
  assert.equal(backoffSeconds(0, 0.5), BACKOFF.first_s);
  assert.equal(backoffSeconds(1, 0.5), 2 * BACKOFF.first_s);
  assert.equal(backoffSeconds(30, 0.5), BACKOFF.max_s);
  assert.ok(backoffSeconds(2, 0) >= 4 * BACKOFF.first_s * (1 - BACKOFF.jitter) - 1e-12);
  assert.ok(backoffSeconds(2, 0.999) <= 4 * BACKOFF.first_s * (1 + BACKOFF.jitter));
});

test('the page offers version 6 (interest: far) and the older ones', () => {
  assert.deepEqual([...PAGE_VERSIONS].sort(), [1, 2, 3, 4, 5, 6, 7]);
  assert.equal(negotiateVersion(PAGE_VERSIONS), 7);
  assert.equal(negotiateVersion(PAGE_VERSIONS, [5, 4, 3, 2, 1]), 5, 'a server of version 5 still gets 5');
  assert.equal(negotiateVersion(PAGE_VERSIONS, [4, 3, 2, 1]), 4, 'a server of version 4 still gets 4');
  assert.equal(negotiateVersion(PAGE_VERSIONS, [3, 2, 1]), 3, 'a server of version 3 still gets 3');
});

test('continuation frames are decoded and announced; pose frames stay binary; a bad one is a protocol error', () => {
  const conn = new Connection({ url: 'ws://unused', room: 'r', role: 'spectator', name: 'n' });
  const seen = [];
  for (const type of ['continuations', 'binary', 'protocol_error', 'message']) {
    conn.addEventListener(type, (e) => seen.push([type, e.detail]));
  }
  const frame = { time_ms: 4000, continuations: [{ avatar: 3, clip: 2, start_offset_ms: 17 }] };
  conn.receive(encodeContinuations(frame).buffer);
  const pose = readFileSync(new URL('../../../protocol/vectors/pose.json', import.meta.url), 'utf8');
  const poseBytes = new Uint8Array(Buffer.from(JSON.parse(pose).find((v) => v.valid).encoded, 'base64')).buffer;
  conn.receive(poseBytes);
  const cut = encodeContinuations(frame).slice(0, -1);  // the last varint's byte is missing
  conn.receive(cut.buffer);
  assert.deepEqual(seen.map(([type]) => type), ['continuations', 'binary', 'protocol_error']);
  assert.deepEqual(seen[0][1], frame);
  assert.equal(seen[1][1], poseBytes);
  assert.equal(seen[2][1].code, 'bad_binary');
});

// A rocket event frame (protocol 5) holds what an events message's launch, end and hp lists
// held: the page takes it as that events message, so the room applies it as before.
test('a rocket event frame is announced as the events message of its records; a bad one is a protocol error', () => {
  const conn = new Connection({ url: 'ws://unused', room: 'r', role: 'spectator', name: 'n' });
  const seen = [];
  for (const type of ['continuations', 'binary', 'protocol_error', 'message']) {
    conn.addEventListener(type, (e) => seen.push([type, e.detail]));
  }
  const frame = {
    time_ms: 61000,
    launched: [{ rocket: 76, shooter: 3, position_m: [1.5, 1.1, -2], velocity_mps: [0, 0, 25], life_ms: 4000 }],
    ended: [
      { rocket: 77, outcome: 'hit', position_m: [1.48, 1.1, -1.95], avatar: 4, part: 'chest', damage: 10 },
      { rocket: 80, outcome: 'obstacle', position_m: [0.1, -0.2, 0.3] },
    ],
    health: [{ avatar: 4, health: 0 }],
  };
  conn.receive(encodeRocketEvents(frame).buffer);
  const cut = encodeRocketEvents(frame).slice(0, -1);  // one byte too few for its health record
  conn.receive(cut.buffer);
  const other = encodeRocketEvents(frame);
  other[2] = 2;  // another format version
  conn.receive(other.buffer);
  assert.deepEqual(seen.map(([type]) => type), ['message', 'protocol_error', 'protocol_error']);
  // Exactly what codec.js makes of the same records sent as JSON, keys in the same order.
  const json = JSON.stringify({
    type: 'events',
    t: 61000,
    launch: [{ r: 76, pl: 3, p: [1500, 1100, -2000], v: [0, 0, 25000], life: 4000 }],
    end: [{ r: 77, how: 'hit', p: [1480, 1100, -1950], a: 4, part: 'chest', dmg: 100 }, { r: 80, how: 'obstacle', p: [100, -200, 300] }],
    hp: [{ a: 4, hp: 0 }],
  });
  const expected = decodeServerMessage(json);
  assert.equal(expected.ok, true, JSON.stringify(expected.error));
  assert.deepEqual(seen[0][1], expected.message);
  assert.equal(JSON.stringify(seen[0][1]), JSON.stringify(expected.message));
  assert.deepEqual([seen[1][1].code, seen[1][1].field], ['bad_binary', '/health']);
  assert.deepEqual([seen[2][1].code, seen[2][1].field], ['unsupported_version', '/version']);
});
