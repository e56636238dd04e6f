// The crowd costs the same number of draws whatever its size: a spectator's page draws a room
// filled to 10 avatars, then to 1000, every one of them posed and drawn, in the same number of
// draw calls (renderer.info.render.calls of the last frame).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, missingPrerequisite, newPage, operatorFill, screenshot, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
const ROOM = 'open_field_dodge';
const TOKEN = 'crowd-test-token';
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

// Fills the room to n avatars and waits until the page holds and draws every one of them, for
// a few frames; returns the last frame's draw calls.
async function drawCallsAt(page, n) {
  await operatorFill(page, ROOM, TOKEN, n);
  await waitFor(page, (k) => window.feint.room.avatars.size === k && window.feint.avatarsDrawn === k,
    n, `${n} avatars held and drawn`, 60000);
  const frames = await page.evaluate(() => window.feint.stats.frames);
  await waitFor(page, (f) => window.feint.stats.frames >= f + 3 && window.feint.avatarsDrawn === window.feint.room.avatars.size,
    frames, 'three more frames', 60000);
  return page.evaluate(() => ({ calls: window.feint.drawCalls, drawn: window.feint.avatarsDrawn }));
}

test('10 and 1000 avatars are drawn in the same number of draw calls', { skip: skip || false, timeout: 240000 }, async () => {
  const server = await startServer(['--scenario', ROOM, '--seed', '3', '--operator-token', TOKEN, '--duration', '300']);
  try {
    const page = await newPage(browser);
    await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=crowd`);
    await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
      && window.feint.room.avatars.size > 0 && window.feint.avatarsDrawn === window.feint.room.avatars.size,
    undefined, 'the spectator to join and draw the room');
    const ten = await drawCallsAt(page, 10);
    const thousand = await drawCallsAt(page, 1000);
    await screenshot(page, 'crowd-1000-avatars');
    assert.equal(ten.drawn, 10);
    assert.equal(thousand.drawn, 1000);
    assert.ok(ten.calls > 0);
    assert.equal(thousand.calls, ten.calls,
      `draw calls: ${ten.calls} with 10 avatars, ${thousand.calls} with 1000`);
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});
