// A spectator follows an avatar and watches its tree: Esc stops following (the overlay and the
// panel go, the HUD asks for a click), and after the server goes away and comes back on its
// port the page subscribes to the followed avatar's tree again by itself.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { freePort, launchBrowser, missingPrerequisite, newPage, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
const ROOM_ARGS = ['--scenario', 'open_field_dodge', '--seed', '5', '--duration', '300'];
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

// Joins as a spectator and follows the first avatar on screen by clicking it; returns its id.
async function joinAndFollow(page, url) {
  await page.goto(`${url}?room=open_field_dodge&role=spectator&name=watcher`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
    && window.feint.room.avatars.size > 0 && window.feint.stats.frames > 5, undefined, 'the spectator to join');
  await waitFor(page, (text) => document.getElementById('hud-extra').textContent === text,
    'click an avatar to follow it', 'the HUD to ask for a click');
  await waitFor(page, () => [...window.feint.room.avatars.keys()].some((id) => {
    const s = window.feint.screenOf(id);
    return s && s[0] > 20 && s[0] < 620 && s[1] > 20 && s[1] < 340;
  }), undefined, 'an avatar on screen');
  // The avatars walk and dodge: one may leave the spot between reading where it stands and the
  // click landing, so a click that follows nobody is made again where an avatar stands then.
  for (let attempt = 1; ; attempt++) {
    const target = await page.evaluate(() => {
      for (const id of window.feint.room.avatars.keys()) {
        const s = window.feint.screenOf(id);
        if (s && s[0] > 20 && s[0] < 620 && s[1] > 20 && s[1] < 340) return { id, x: s[0], y: s[1] };
      }
      return null;
    });
    if (target) await page.mouse.click(target.x, target.y);
    try {
      await waitFor(page, () => window.feint.following !== null, undefined, 'a click to follow an avatar', 2000);
      break;
    } catch (e) {
      if (attempt === 5) throw e;
    }
  }
  await waitFor(page, () => window.feint.following !== null && window.feint.stats.trees >= 1
    && window.feint.overlay.tree !== null, undefined, 'the followed avatar\'s tree to be drawn', 30000);
  const id = await page.evaluate(() => window.feint.following);
  await waitFor(page, (text) => document.getElementById('hud-extra').textContent === text,
    `following #${id} (Esc: stop)`, 'the HUD to name the followed avatar');
  return id;
}

test('Esc stops following: the overlay and the tree panel go, the HUD asks for a click again', { skip: skip || false }, async () => {
  const server = await startServer(ROOM_ARGS);
  try {
    const page = await newPage(browser);
    await joinAndFollow(page, server.url);
    assert.equal(await page.isVisible('#tree-panel'), true);
    await page.keyboard.press('Escape');
    await waitFor(page, () => window.feint.following === null && window.feint.overlay.tree === null,
      undefined, 'Esc to stop following');
    assert.equal(await page.isHidden('#tree-panel'), true);
    assert.equal(await page.evaluate(() => window.feint.avatars.selected), null);
    await waitFor(page, (text) => document.getElementById('hud-extra').textContent === text,
      'click an avatar to follow it', 'the HUD to ask for a click again');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

test('after a reconnect the spectator gets the followed avatar\'s tree again', { skip: skip || false }, async () => {
  const port = await freePort();
  let server = await startServer(ROOM_ARGS, { port });
  try {
    const page = await newPage(browser);
    const id = await joinAndFollow(page, server.url);
    await server.stop('SIGKILL');
    await waitFor(page, () => window.feint.conn.state === 'reconnecting', undefined, 'the page to notice the loss');
    const treesBefore = await page.evaluate(() => window.feint.stats.trees);
    server = await startServer(ROOM_ARGS, { port });
    await waitFor(page, () => window.feint.conn.state === 'joined' && window.feint.conn.joins === 2,
      undefined, 'the page to rejoin', 30000);
    await waitFor(page, (n) => window.feint.stats.trees > n, treesBefore, 'a tree after the rejoin');
    assert.equal(await page.evaluate(() => window.feint.following), id);
    assert.equal(await page.evaluate(() => window.feint.overlay.tree.avatar), id);
    await page.close();
  } finally {
    await server.stop();
  }
});
