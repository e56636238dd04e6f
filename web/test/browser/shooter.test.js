// A shooter walks with the keys and fires from where it walked to: the page keeps the server's
// idea of its camera current (a shot more than 1 m from it would be refused), and the HUD counts
// the shots.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, missingPrerequisite, newPage, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
let server;
let browser;

before(async () => {
  if (skip) return;
  server = await startServer(['--scenario', 'open_field_dodge', '--seed', '3', '--duration', '300']);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

const acks = (page) => page.evaluate(() => window.feint.stats.accepted + window.feint.stats.refused);

async function fireAndWait(page) {
  const before = await acks(page);
  await page.mouse.click(320, 180);
  await waitFor(page, (n) => window.feint.stats.accepted + window.feint.stats.refused > n, before, 'a fire_ack');
}

test('a shooter walks with W and its next shot, from 3 m on, is accepted; the HUD counts both', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=open_field_dodge&role=shooter&name=walker`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.libraryLoaded
    && window.feint.player > 0 && window.feint.stats.frames > 5, undefined, 'the shooter to join');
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
