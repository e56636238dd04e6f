// The shooter as a game (protocol 4) in the page, against the real server with the web tests'
// rooms (test/fixtures/rooms/): an avatar knocked out by the room's launcher lies, shows in the
// kill feed and stands again at its respawn; a real bot's hits and knockouts fill the scoreboard
// (and its row goes when it leaves); the page's own rockets flash its hit markers; a room with
// rounds shows the round timer, turning rounds.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import {
  BOT_BIN, launchBrowser, missingPrerequisite, newPage, roomFile, screenshot, startBot, startServer, waitFor,
} from './harness.js';

const skip = missingPrerequisite();
const skipBot = skip || (existsSync(BOT_BIN) ? '' : `no bot binary at ${BOT_BIN} (build it first)`);
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

const serve = (room) => startServer(['--scenario', roomFile(room), '--seed', '5', '--duration', '300']);

async function joinAsSpectator(page, url, room) {
  await page.goto(`${url}?room=${room}&role=spectator&name=watcher`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
    && window.feint.conn.welcome.version === 7 && window.feint.room.avatars.size > 0 && window.feint.stats.frames > 5,
  undefined, `the page to join ${room} in protocol 6`);
}

test('an avatar knocked out by the launcher lies, is in the kill feed, and respawns standing', { skip: skip || false }, async () => {
  const server = await serve('ko_launcher');
  try {
    const page = await newPage(browser);
    await joinAsSpectator(page, server.url, 'ko_launcher');
    // What the page holds of avatar 0 at each respawn, as it applies it.
    await page.evaluate(() => {
      window.respawns = [];
      window.feint.room.addEventListener('respawn', (e) => {
        const track = window.feint.room.avatars.get(e.detail.avatar).track;
        window.respawns.push({ ...e.detail, held: track.size, first_start_s: track.segment(0)?.start_time_s });
      });
    });
    await waitFor(page, () => window.feint.room.avatars.get(0)?.knocked_out === true, undefined, 'a knockout', 30000);
    await waitFor(page, () => {
      const item = document.querySelector('#killfeed li[data-avatar="0"][data-by="0"]');
      return item !== null && item.textContent === 'launcher knocked out avatar 0';
    }, undefined, 'the knockout in the kill feed');
    // It lies: the knockout clip plays and its pelvis comes down, while it is still knocked out.
    await waitFor(page, () => {
      const f = window.feint;
      const a = f.room.avatars.get(0);
      const playing = a.track.current(f.serverTime());
      const p = f.pelvis(0);
      return a.knocked_out && playing !== null && f.room.motionLibrary.clips.get(playing.clip).knockout && p[1] < 0.5;
    }, undefined, 'the knocked-out avatar to lie on the ground');
    await screenshot(page, 'game-knockout');
    // It stands again: a spawn of the held avatar, its old segments dropped.
    await waitFor(page, () => {
      const f = window.feint;
      const a = f.room.avatars.get(0);
      const p = f.pelvis(0);
      return window.respawns.length > 0 && !a.knocked_out && p[1] > 0.8;
    }, undefined, 'the avatar to respawn standing', 15000);
    const respawn = await page.evaluate(() => window.respawns[0]);
    assert.equal(respawn.avatar, 0);
    assert.ok(respawn.first_start_s >= respawn.time_s - 0.002,
      `after the respawn the page holds a segment from before it: ${JSON.stringify(respawn)}`);
    const state = await page.evaluate(() => ({
      health: window.feint.room.avatars.get(0).health, errors: window.feint.stats.errors,
      timer: document.getElementById('round-timer').hidden, scoreboard: document.getElementById('scoreboard').hidden,
    }));
    assert.equal(state.health, 10, 'its health is restored');
    assert.deepEqual(state.errors, [], 'the stream went on after the respawn');
    assert.equal(state.timer, true, 'no round timer in a room without rounds');
    assert.equal(state.scoreboard, true, 'the launcher has no score: nobody to list');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

test('the scoreboard shows a real bot\'s hits and knockouts, and drops its row when it leaves', { skip: skipBot || false }, async () => {
  const server = await serve('ko_players');
  let bot = null;
  try {
    const page = await newPage(browser);
    await joinAsSpectator(page, server.url, 'ko_players');
    bot = startBot(['fire', '--url', `ws://127.0.0.1:${server.port}/ws`, '--room', 'ko_players', '--name', 'gunner',
      '--dist', '4', '--interval', '0.5', '--duration', '120', '--progress', '0', '--seed', '3']);
    const row = 'tr[data-player]';
    await waitFor(page, (sel) => [...document.querySelectorAll(`#scoreboard ${sel}`)]
      .some((tr) => tr.cells[0].textContent.startsWith('gunner') && Number(tr.dataset.hits) > 0), row,
    'the scoreboard to show the bot\'s hits', 30000);
    await waitFor(page, (sel) => [...document.querySelectorAll(`#scoreboard ${sel}`)]
      .some((tr) => tr.cells[0].textContent.startsWith('gunner') && Number(tr.dataset.knockouts) > 0), row,
    'the scoreboard to show the bot\'s knockouts', 30000);
    const seen = await page.evaluate(() => {
      const tr = [...document.querySelectorAll('#scoreboard tr[data-player]')].find((r) => r.cells[0].textContent.startsWith('gunner'));
      const id = Number(tr.dataset.player);
      return {
        id, role: window.feint.room.players.get(id)?.role, name: tr.cells[0].textContent,
        shots: Number(tr.dataset.shots), hits: Number(tr.dataset.hits), knockouts: Number(tr.dataset.knockouts),
        cells: [...tr.cells].map((c) => c.textContent), visible: !document.getElementById('scoreboard').hidden,
        feed: [...document.querySelectorAll('#killfeed li')].map((li) => [li.dataset.by, li.textContent]),
      };
    });
    assert.equal(seen.visible, true);
    assert.equal(seen.role, 'shooter');
    assert.ok(seen.shots >= seen.hits && seen.hits >= seen.knockouts, JSON.stringify(seen));
    assert.deepEqual(seen.cells, [seen.name, String(seen.hits), String(seen.knockouts),
      `${Math.round((100 * seen.hits) / seen.shots)}%`]);
    assert.ok(seen.feed.some(([by, text]) => by === String(seen.id) && new RegExp(`^${seen.name} knocked out avatar \\d+$`).test(text)),
      `the kill feed names the bot: ${JSON.stringify(seen.feed)}`);
    await screenshot(page, 'game-scoreboard');
    await bot.stop();
    bot = null;
    await waitFor(page, (id) => document.querySelector(`#scoreboard tr[data-player="${id}"]`) === null
      && !window.feint.room.scores.has(id), seen.id, 'the bot\'s row to go when it leaves');
    assert.deepEqual(await page.evaluate(() => window.feint.stats.errors), []);
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    if (bot) await bot.stop();
    await server.stop();
  }
});

test('the page\'s own shooter: a rocket that knocks an avatar out flashes the hit markers and scores in its row', { skip: skip || false }, async () => {
  const server = await serve('ko_players');
  try {
    const page = await newPage(browser);
    await page.goto(`${server.url}?room=ko_players&role=shooter&name=Ada`);
    await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
      && window.feint.player > 0 && window.feint.stats.frames > 5, undefined, 'the shooter to join');
    // The first camera spot looks at the field's centre, where avatar 0 stands: fire there, one
    // rocket at a time, until one knocks it out (it dodges some).
    for (let shot = 0; shot < 40; ++shot) {
      const ended = await page.evaluate(() => window.feint.stats.ended);
      await page.mouse.click(320, 185);
      await waitFor(page, (n) => window.feint.stats.ended > n || window.feint.stats.refused > 0, ended, 'our rocket\'s end');
      if (await page.evaluate(() => window.feint.hud.markers.ko > 0)) break;
    }
    const seen = await page.evaluate(() => ({
      stats: window.feint.stats, markers: window.feint.hud.markers,
      kind: document.getElementById('hitmarker').dataset.kind,
    }));
    assert.equal(seen.stats.refused, 0, seen.stats.last_refusal);
    assert.ok(seen.markers.ko > 0, `no knockout in ${seen.stats.shots} shots: ${JSON.stringify(seen)}`);
    assert.ok(seen.markers.hit >= seen.markers.ko, 'the knocking-out hit flashed the hit marker too');
    assert.equal(seen.kind, 'ko');
    assert.equal(seen.stats.knockouts, seen.markers.ko);
    await waitFor(page, (ko) => {
      const tr = document.querySelector(`#scoreboard tr.me[data-player="${window.feint.player}"]`);
      return tr !== null && Number(tr.dataset.knockouts) >= ko && Number(tr.dataset.hits) >= ko
        && Number(tr.dataset.shots) === window.feint.stats.accepted;
    }, seen.markers.ko, 'our row of the scoreboard to count the shots and the knockout');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

test('a room with rounds shows the round timer counting down, and the next round when it turns', { skip: skip || false }, async () => {
  const server = await serve('rounds');
  try {
    const page = await newPage(browser);
    await joinAsSpectator(page, server.url, 'rounds');
    await waitFor(page, () => !document.getElementById('round-timer').hidden
      && document.getElementById('round-timer').dataset.round !== undefined, undefined, 'the round timer');
    const first = await page.evaluate(() => {
      const e = document.getElementById('round-timer');
      return { round: Number(e.dataset.round), left: Number(e.dataset.leftS), text: e.textContent, held: window.feint.room.round };
    });
    assert.match(first.text, new RegExp(`^round ${first.round}  0:0[0-4]$`));
    assert.ok(first.left >= 0 && first.left <= 4, JSON.stringify(first));
    assert.equal(first.held.round, first.round);
    await waitFor(page, (r) => Number(document.getElementById('round-timer').dataset.round) === r + 1,
      first.round, 'the next round', 15000);
    const next = await page.evaluate(() => {
      const e = document.getElementById('round-timer');
      return { left: Number(e.dataset.leftS), text: e.textContent, held: window.feint.room.round };
    });
    assert.equal(next.held.round, first.round + 1);
    assert.equal(next.held.end_ms - first.held.end_ms, 4000, 'rounds of 4 s');
    assert.ok(next.left >= 3 && next.left <= 4, `a new round has about 4 s left: ${JSON.stringify(next)}`);
    // It counts down.
    await waitFor(page, (left) => Number(document.getElementById('round-timer').dataset.leftS) < left, next.left,
      'the timer to count down');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});
