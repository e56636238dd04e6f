// The connection's clock estimate and reconnection backoff (src/net.js) without a network.
import { test } from 'node:test';
import assert from 'node:assert/strict';

// net.js imports the codec by the path the server serves it at; give node that path.
import { register } from 'node:module';
register('./protocolPath.mjs', import.meta.url);
const { BACKOFF, ServerClock, backoffSeconds } = await import('../../src/net.js');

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
