// The page's sound against the real server (the web tests' ko_launcher room: the launcher fires
// every 3 s, its rockets hit and knock out): no AudioContext before a gesture; the mute button
// and the M key toggle the sound, the state survives a reload; unmuted, the launches, hits and
// knockouts play (counted: headless Chromium runs the context but nothing is heard), muted none.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, missingPrerequisite, newPage, roomFile, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
let server;
let browser;

before(async () => {
  if (skip) return;
  server = await startServer(['--scenario', roomFile('ko_launcher'), '--seed', '5', '--duration', '300']);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

const joined = (page) => waitFor(page, () => window.feint && window.feint.conn.state === 'joined'
  && window.feint.motionsLoaded && window.feint.stats.frames > 5, undefined, 'the page to join');
const muteState = (page) => page.evaluate(() => ({
  attribute: document.getElementById('mute').dataset.muted,
  pressed: document.getElementById('mute').getAttribute('aria-pressed'),
  muted: window.feint.sound.muted,
  stored: localStorage.getItem('feint.muted'),
  state: window.feint.sound.state,
}));

test('the mute button and M toggle the sound, the state survives a reload, and only unmuted sounds play', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=ko_launcher&role=spectator&name=listener`);
  await joined(page);
  let s = await muteState(page);
  assert.deepEqual(s, { attribute: 'false', pressed: 'false', muted: false, stored: null, state: 'locked' },
    'unmuted, and no AudioContext before a gesture');
  // A launch before any gesture is not played: the context does not exist yet.
  await waitFor(page, () => window.feint.sound.skipped.locked > 0, undefined, 'a sound before any gesture', 15000);
  assert.equal(await page.evaluate(() => window.feint.sound.played), 0);

  await page.click('#mute');
  s = await muteState(page);
  assert.deepEqual({ ...s, state: undefined }, { attribute: 'true', pressed: 'true', muted: true, stored: '1', state: undefined });
  assert.notEqual(s.state, 'locked', 'the click made the AudioContext');
  assert.match(await page.textContent('#mute'), /sound off/);

  await page.reload();
  await joined(page);
  s = await muteState(page);
  assert.deepEqual({ ...s, state: undefined }, { attribute: 'true', pressed: 'true', muted: true, stored: '1', state: undefined },
    'still muted after a reload');

  // M unmutes (and, a gesture, makes the context): the launcher's rockets are heard.
  await page.keyboard.press('KeyM');
  s = await muteState(page);
  assert.equal(s.attribute, 'false');
  assert.equal(s.stored, '0');
  await waitFor(page, () => window.feint.sound.state === 'running', undefined, 'the AudioContext to run');
  await waitFor(page, () => {
    const c = window.feint.sound.counts;
    return c.launch > 0 && c.flight > 0 && c.hit > 0 && c.knockout > 0;
  }, undefined, 'a launch, its whoosh, its hit and the knockout to play', 20000);

  // Muted again with M: the next sounds are skipped, none played.
  await page.keyboard.press('KeyM');
  assert.equal((await muteState(page)).attribute, 'true');
  const before = await page.evaluate(() => ({ played: window.feint.sound.played, muted: window.feint.sound.skipped.muted }));
  await waitFor(page, (n) => window.feint.sound.skipped.muted > n, before.muted, 'a sound while muted', 15000);
  assert.equal(await page.evaluate(() => window.feint.sound.played), before.played);
  assert.deepEqual(page.errors, []);
  await page.close();
});
