// The page against the real server: join, WebGL drawing, moving avatars, the shooter's fire
// counted by the server, the spectator's tree overlay. Screenshots go to the artefacts folder.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { pngChunks } from './apng.js';
import {
  captureAnimation, distinctColours, launchBrowser, metric, missingPrerequisite, newPage, screenshot, startServer, waitFor,
} from './harness.js';

const skip = missingPrerequisite();
let server;
let browser;

before(async () => {
  if (skip) return;
  server = await startServer(['--scenario', 'arena_crowd', '--seed', '7', '--duration', '300']);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

const joined = (page) => waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded,
  undefined, 'the page to join its room');

test('the join form lists the rooms and its link drops you into the room', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(server.url);
  await page.waitForSelector('#join:not([hidden])');
  await page.waitForSelector('#join-room option[value="arena_crowd"]', { state: 'attached' });
  await page.selectOption('#join-role', 'spectator');
  await page.fill('#join-name', 'Ada');
  await Promise.all([page.waitForURL(/role=spectator/), page.click('#join-go')]);
  const url = new URL(page.url());
  assert.equal(url.searchParams.get('room'), 'arena_crowd');
  assert.equal(url.searchParams.get('name'), 'Ada');
  await joined(page);
  // The server counts us as a player, under our name.
  await waitFor(page, () => [...window.feint.room.players.values()].some((p) => p.name === 'Ada'),
    undefined, 'our join event');
  assert.equal(await page.textContent('#hud-state'), 'joined');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a spectator sees a drawn world whose avatars move, and a followed avatar\'s tree', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=arena_crowd&role=spectator&name=watcher`);
  await joined(page);
  await waitFor(page, () => window.feint.room.avatars.size >= 12 && window.feint.pelvis(0) !== null && window.feint.stats.frames > 5,
    undefined, 'avatars posed');
  const png = await screenshot(page, 'spectator-world');
  const colours = await distinctColours(page, png);
  assert.ok(colours > 40, `the canvas looks blank: ${colours} distinct colours`);

  // Avatars move: at least three of the crowd go 0.2 m from where they stood (waited for, as
  // a slow build plans fewer nodes a tick and the crowd may start later).
  const first = await page.evaluate(() => [...window.feint.room.avatars.keys()]
    .map((id) => [id, window.feint.pelvis(id)]));
  await waitFor(page, (start) => start.filter(([id, p]) => {
    const q = window.feint.pelvis(id);
    return q !== null && Math.hypot(p[0] - q[0], p[2] - q[2]) > 0.2;
  }).length >= 3, first, 'three avatars to move 0.2 m', 20000);

  // Click an avatar: the page follows it and draws its tree.
  const target = await page.evaluate(() => {
    for (const id of window.feint.room.avatars.keys()) {
      const s = window.feint.screenOf(id);
      if (s && s[0] > 40 && s[0] < 600 && s[1] > 80 && s[1] < 340) return { id, x: s[0], y: s[1] };
    }
    return null;
  });
  assert.ok(target, 'no avatar on screen to click');
  await page.mouse.click(target.x, target.y);
  await waitFor(page, () => window.feint.following !== null, undefined, 'the click to pick an avatar');
  // A tree that just chose (re-rooted) or started over may hold its root alone for a tick or
  // two, more so on a loaded or sanitized build: wait for one that has grown.
  await waitFor(page, () => window.feint.stats.trees >= 2 && window.feint.overlay.tree !== null &&
    window.feint.overlay.tree.nodes.length > 1, undefined, 'a grown tree of the followed avatar');
  const tree = await page.evaluate(() => ({
    nodes: window.feint.overlay.tree.nodes.length, total: window.feint.overlay.tree.total_nodes,
    avatar: window.feint.overlay.tree.avatar, following: window.feint.following,
  }));
  assert.ok(tree.nodes >= 1, `the overlay holds ${tree.nodes} nodes`);
  assert.ok(tree.total >= tree.nodes);
  assert.equal(tree.avatar, tree.following);
  const panel = await page.textContent('#tree-panel');
  assert.match(panel, new RegExp(`nodes in the tree: ${'\\d+'}`));
  assert.equal(await page.isVisible('#tree-panel'), true);
  await page.waitForTimeout(300);
  await screenshot(page, 'spectator-tree');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a shooter\'s click fires a rocket the server counts', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  const before = await metric(server.url, 'feint_rockets_launched_total', 'source="player"');
  await page.goto(`${server.url}?room=arena_crowd&role=shooter&name=gunner`);
  await joined(page);
  await waitFor(page, () => window.feint.player > 0 && window.feint.stats.frames > 5, undefined, 'a drawn first frame');
  assert.equal(await page.isVisible('#crosshair'), true);
  await page.mouse.click(320, 180);
  await waitFor(page, () => window.feint.stats.accepted + window.feint.stats.refused >= 1, undefined, 'a fire_ack');
  const stats = await page.evaluate(() => window.feint.stats);
  assert.equal(stats.accepted, 1, `fire refused: ${stats.last_refusal} ${JSON.stringify(stats.errors)}`);
  // The launch comes back as an event under our player id, and the server's counter rose.
  await waitFor(page, () => [...window.feint.room.rockets.values()].some((r) => r.shooter === window.feint.player)
    || window.feint.stats.ended > 0, undefined, 'our rocket in the launch events');
  const afterCount = await metric(server.url, 'feint_rockets_launched_total', 'source="player"');
  assert.ok(afterCount >= (Number.isNaN(before) ? 0 : before) + 1, `player rockets ${before} -> ${afterCount}`);
  await page.waitForTimeout(150);
  await screenshot(page, 'shooter');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a spectator following an avatar under the launchers\' rockets: an animated capture', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=arena_crowd&role=spectator&name=camera&follow=4`);
  await joined(page);
  await waitFor(page, () => window.feint.following === 4 && window.feint.stats.frames > 5,
    undefined, 'the page to follow avatar 4');
  // A rocket in flight at the followed avatar's part of the crowd, so the capture shows a dodge.
  await waitFor(page, () => window.feint.room.rockets.size > 0, undefined, 'a rocket in flight', 30000);
  // Closer: the orbit camera's wheel zoom, about the followed avatar.
  await page.mouse.move(320, 200);
  for (let i = 0; i < 4; ++i) await page.mouse.wheel(0, -250);
  const frames = 24;
  const apng = await captureAnimation(page, 'dodging', frames, 125, { x: 140, y: 80, width: 360, height: 160 });
  const chunks = pngChunks(apng);
  assert.equal(chunks.filter((c) => c.type === 'fcTL').length, frames);
  assert.equal(chunks[1].type, 'acTL');
  assert.deepEqual(page.errors, []);
  await page.close();
});
