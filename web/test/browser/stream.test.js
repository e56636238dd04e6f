// A room larger than one keyframe holds: a spectator's page joins 2500 avatars, gets the
// keyframe in parts, holds and draws every avatar, and plays the stream of protocol version 7
// (as version 3, it leaves out the segments the page predicts and sends the others that follow
// their predecessor as continuation frames) without a decode error or a lost continuation; a
// shooter's page holds and draws only the avatars of its interest.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { ARTIFACTS_DIR, REPO_DIR, launchBrowser, missingPrerequisite, newPage, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
const ROOM = 'stream_crowd_page';
const AVATARS = 2500;
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

// quiet_field grown to AVATARS avatars a metre apart, written among the test's artefacts.
function writeScenario() {
  const room = JSON.parse(readFileSync(path.join(REPO_DIR, 'scenarios/rooms/quiet_field.json'), 'utf8'));
  room.name = ROOM;
  room.description = 'A crowd larger than one keyframe holds, for the page\'s split keyframe test.';
  room.avatars = { count: AVATARS, max: AVATARS, spacing_m: 1.0, health: 100 };
  room.budget = { nodes_per_tick: 2 };
  mkdirSync(ARTIFACTS_DIR, { recursive: true });
  const file = path.join(ARTIFACTS_DIR, `${ROOM}.json`);
  writeFileSync(file, JSON.stringify(room, null, 1));
  return file;
}

test('a page joins 2500 avatars through a split keyframe and draws every one', { skip: skip || false, timeout: 180000 }, async () => {
  const server = await startServer(['--scenario', writeScenario(), '--planner-threads', '1', '--duration', '170']);
  try {
    const page = await newPage(browser);
    await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=stream`);
    await waitFor(page, () => window.feint && window.feint.conn.state === 'joined', undefined, 'the page to join');
    await waitFor(page, (n) => window.feint.motionsLoaded && window.feint.room.keyframeComplete
      && window.feint.room.avatars.size === n && window.feint.avatarsDrawn === n,
    AVATARS, `${AVATARS} avatars held and drawn`, 120000);
    const state = await page.evaluate(() => {
      const room = window.feint.room;
      let withSegments = 0;
      let withHealth = 0;  // from the keyframe: an avatar known only from its segments has none
      for (const a of room.avatars.values()) {
        if (a.track.size > 0) ++withSegments;
        if (a.health === 100) ++withHealth;
      }
      return { avatars: room.avatars.size, withSegments, withHealth };
    });
    assert.equal(state.avatars, AVATARS);
    assert.equal(state.withSegments, AVATARS);
    assert.equal(state.withHealth, AVATARS, 'every avatar known from the keyframe\'s parts');
    // The stream goes on: a few more seconds of events, posed from implicit segments too, and
    // segments that came as continuations.
    assert.equal(await page.evaluate(() => window.feint.conn.welcome.version), 7);
    const posedBefore = await page.evaluate(() => window.feint.stats.frames);
    await waitFor(page, (f) => window.feint.stats.frames >= f + 30, posedBefore, '30 more frames', 60000);
    await waitFor(page, () => window.feint.room.continued > 0, undefined, 'a continuation applied', 60000);
    const errors = await page.evaluate(() => window.feint.stats.errors.slice());
    assert.deepEqual(errors, [], 'no decode, keyframe or continuation error on the page');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

// Protocol 6: a shooter's page in the same crowd gets the avatars of its interest only (the
// room's default: the 256 nearest its camera within 60 m), draws them, and plays on.
test('a shooter\'s page in 2500 avatars holds and draws the 256 of its interest', { skip: skip || false, timeout: 180000 }, async () => {
  const server = await startServer(['--scenario', writeScenario(), '--planner-threads', '1', '--duration', '170']);
  try {
    const page = await newPage(browser);
    await page.goto(`${server.url}?room=${ROOM}&role=shooter&name=near`);
    await waitFor(page, () => window.feint && window.feint.conn.state === 'joined', undefined, 'the page to join');
    assert.equal(await page.evaluate(() => window.feint.conn.welcome.version), 7);
    // The keyframe holds the whole room; once its camera is known the far ones go.
    await waitFor(page, () => window.feint.motionsLoaded && window.feint.room.keyframeComplete
      && window.feint.room.avatars.size === 256 && window.feint.avatarsDrawn === 256,
    undefined, '256 avatars held and drawn', 120000);
    const posedBefore = await page.evaluate(() => window.feint.stats.frames);
    await waitFor(page, (f) => window.feint.stats.frames >= f + 30, posedBefore, '30 more frames', 60000);
    await waitFor(page, () => window.feint.room.continued > 0, undefined, 'a continuation applied', 60000);
    const held = await page.evaluate(() => window.feint.room.avatars.size);
    assert.ok(held <= 256, `${held} avatars held`);
    const errors = await page.evaluate(() => window.feint.stats.errors.slice());
    assert.deepEqual(errors, [], 'no decode, keyframe or continuation error on the page');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});
