// A lab run watched in the browser: feint-lab run --record writes the points of Figure 6.25 D as
// runs the server plays again, feint-server --watch serves one live, the lab page links to it,
// and the link opens a spectator who follows the avatar and draws its tree while rockets fly. A
// recorded run of a scene variant serves the variant's scene for the page to draw.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {
  REPO_DIR, SERVER_BIN, launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor,
} from './harness.js';

/** The lab binary, beside the server's (FEINT_LAB_BIN overrides). */
const LAB_BIN = process.env.FEINT_LAB_BIN || path.join(path.dirname(SERVER_BIN), 'feint-lab');
const skip = missingPrerequisite() || (existsSync(LAB_BIN) ? '' : `no lab binary at ${LAB_BIN}`);
let dir;
let server;
let browser;

before(async () => {
  if (skip) return;
  dir = mkdtempSync(path.join(os.tmpdir(), 'feint-watch-'));
  execFileSync(LAB_BIN, ['run', path.join(REPO_DIR, 'scenarios/experiments/fig6_25d.json'), '--quick',
    '--quiet', '--jobs', '2', '--out', path.join(dir, 'out'), '--record', dir]);
  // Point 1: rockets from 10 m.
  server = await startServer(['--watch', path.join(dir, 'fig6_25d_p1.recording')]);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the lab page links to a recorded run, which plays live with the avatar followed and its tree drawn', { skip: skip || false }, async () => {
  assert.match(server.output(), /watch fig6_25d_p1 at http:\/\/[\d.]+:\d+\/\?room=fig6_25d_p1&role=spectator&follow=0/);
  const page = await newPage(browser);
  await page.goto(`${server.url}lab.html`);
  await waitFor(page, () => window.feintLab && window.feintLab.done, undefined, 'the lab page to finish', 30000);
  const lab = await page.evaluate(() => window.feintLab);
  assert.deepEqual(lab.errors, []);
  assert.deepEqual(lab.watch, ['/?room=fig6_25d_p1&role=spectator&follow=0']);
  await page.click('section[data-name="fig6_25d"] a.watch');
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
    && window.feint.room.avatars.size === 1, undefined, 'the spectator to join the recorded room');
  await waitFor(page, () => window.feint.following === 0 && window.feint.stats.trees >= 2
    && window.feint.overlay.tree !== null, undefined, 'the page to follow avatar 0 and draw its tree');
  // The launcher of the recorded point fires from 10 m at 20 m/s, up to 20 in flight.
  await waitFor(page, () => window.feint.room.rockets.size > 0, undefined, 'a rocket in flight');
  await waitFor(page, (text) => document.getElementById('hud-extra').textContent === text,
    'following #0 (Esc: stop)', 'the HUD to name the followed avatar');
  await screenshot(page, 'replay');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a recorded run of a scene variant serves the variant it plays', { skip: skip || false }, async () => {
  const variants = mkdtempSync(path.join(os.tmpdir(), 'feint-watch-variant-'));
  try {
    execFileSync(LAB_BIN, ['run', path.join(REPO_DIR, 'scenarios/experiments/scene_variants.json'), '--quick',
      '--quiet', '--jobs', '2', '--out', path.join(variants, 'out'), '--record', variants]);
    // Point 2: scene C, its first repeat's variant (the seed the room file names).
    const room = JSON.parse(readFileSync(path.join(variants, 'scene_variants_p2.json'), 'utf8'));
    assert.equal(room.scene, 'narrow_gap');
    const watched = await startServer(['--watch', path.join(variants, 'scene_variants_p2.recording')]);
    try {
      const expected = JSON.parse(execFileSync(LAB_BIN, ['variant',
        path.join(REPO_DIR, 'scenarios/scenes/narrow_gap.json'), '--seed', String(room.scene_variant)]).toString());
      const rooms = await (await fetch(`${watched.url}rooms`)).json();
      assert.deepEqual(rooms.map((r) => [r.name, r.scene]), [['scene_variants_p2', expected.name]]);
      const served = await fetch(`${watched.url}scenes/${expected.name}.json`);
      assert.equal(served.status, 200);
      assert.deepEqual(await served.json(), expected);
    } finally {
      await watched.stop();
    }
  } finally {
    rmSync(variants, { recursive: true, force: true });
  }
});
