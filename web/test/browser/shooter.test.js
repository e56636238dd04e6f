// A shooter walks with the keys and fires from where it walked to: the page keeps the server's
// idea of its camera current (a shot more than 1 m from it would be refused), and the HUD counts
// the shots. After a reconnect it tells the new server its camera again and can fire at once.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { freePort, launchBrowser, missingPrerequisite, newPage, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
const ROOM_ARGS = ['--scenario', 'open_field_dodge', '--seed', '3', '--duration', '300'];
let server;
let browser;

before(async () => {
  if (skip) return;
  server = await startServer(ROOM_ARGS);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

async function joinAsShooter(page, url) {
  await page.goto(`${url}?room=open_field_dodge&role=shooter&name=walker`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
    && window.feint.player > 0 && window.feint.stats.frames > 5, undefined, 'the shooter to join');
}

const acks = (page) => page.evaluate(() => window.feint.stats.accepted + window.feint.stats.refused);

async function fireAndWait(page) {
  const before = await acks(page);
  await page.mouse.click(320, 180);
  await waitFor(page, (n) => window.feint.stats.accepted + window.feint.stats.refused > n, before, 'a fire_ack');
}

test('a shooter walks with W and its next shot, from 3 m on, is accepted; the HUD counts both', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await joinAsShooter(page, server.url);
  await fireAndWait(page);
  const start = await page.evaluate(() => window.feint.cameraPosition());
  await page.keyboard.down('KeyW');
  try {
    await waitFor(page, (p) => {
      const q = window.feint.cameraPosition();
      return Math.hypot(q[0] - p[0], q[2] - p[2]) >= 3;
    }, start, 'the eye to walk 3 m');
  } finally {
    await page.keyboard.up('KeyW');
  }
  await fireAndWait(page);
  const stats = await page.evaluate(() => window.feint.stats);
  assert.equal(stats.accepted, 2, `refused: ${stats.last_refusal} ${JSON.stringify(stats.errors)}`);
  assert.equal(stats.shots, 2);
  await waitFor(page, () => /^shots 2, hits \d+, hit rate /.test(document.getElementById('hud-extra').textContent),
    undefined, 'the HUD to count two shots');
  assert.match(await page.textContent('#hud-role'), /^shooter walker \(player \d+\)$/);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('after a reconnect the shooter\'s first shot is accepted: the page sent its camera again', { skip: skip || false }, async () => {
  const port = await freePort();
  let restarted = await startServer(ROOM_ARGS, { port });
  try {
    const page = await newPage(browser);
    await joinAsShooter(page, restarted.url);
    await restarted.stop('SIGKILL');
    await waitFor(page, () => window.feint.conn.state === 'reconnecting', undefined, 'the page to notice the loss');
    restarted = await startServer(ROOM_ARGS, { port });
    await waitFor(page, () => window.feint.conn.state === 'joined' && window.feint.conn.joins === 2,
      undefined, 'the page to rejoin', 30000);
    await fireAndWait(page);
    const stats = await page.evaluate(() => window.feint.stats);
    assert.equal(stats.accepted, 1, `refused: ${stats.last_refusal} ${JSON.stringify(stats.errors)}`);
    await page.close();
  } finally {
    await restarted.stop();
  }
});
