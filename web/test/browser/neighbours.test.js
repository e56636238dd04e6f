// A spectator following an avatar of the crowd sees its neighbours' predicted boxes: the
// avatars whose pelvis stands within 3 m of the followed one's (as the page draws them) are the
// ones the overlay shows, each with its 16 boxes at the 4 times ahead, the tree panel counts
// them, and Esc takes the boxes away with the rest.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
const ROOM = 'arena_crowd';  // 12 avatars 3 m apart, wandering and avoiding one another
const ROOM_ARGS = ['--scenario', ROOM, '--seed', '5', '--duration', '300'];
const RADIUS_M = 3;
const MAX_SHOWN = 8;
const TIMES_AHEAD = 4;  // 0.5, 1.0, 1.5, 2.0 s
const PARTS = 16;
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

// In the page, once the next frame has been drawn (a callback after the frame loop's, before
// any message is handled): the neighbours shown, and the ones the page's own pelvis positions
// put within RADIUS_M of the followed avatar's (ground distance, the MAX_SHOWN nearest).
const sample = ({ radius, max }) => new Promise((resolve) => requestAnimationFrame(() => {
  const f = window.feint;
  const n = f.neighbours;
  const id = f.following;
  const me = f.avatars.pelvis.get(id);
  const near = [];
  for (const [other, p] of f.avatars.pelvis) {
    const a = f.room.avatars.get(other);
    if (other === id || !me || !a || a.track.size === 0) continue;
    const d = Math.hypot(p.x - me.x, p.z - me.z);
    if (d <= radius) near.push([d, other]);
  }
  near.sort((a, b) => a[0] - b[0]);
  resolve({
    following: id, followed: n.followed, visible: n.visible, boxes: n.boxes, shown: n.shownIds(),
    expected: near.slice(0, max).map((e) => e[1]),
  });
}));

// Follows, by a click where it stands, an avatar on screen with the nearest neighbour, until
// the one followed has neighbours shown; returns its id.
async function followOneWithNeighbours(page) {
  for (let attempt = 1; ; attempt++) {
    const target = await page.evaluate(() => {
      const f = window.feint;
      let best = null;
      for (const [id, p] of f.avatars.pelvis) {
        const s = f.screenOf(id);
        if (!s || s[0] < 20 || s[0] > 620 || s[1] < 20 || s[1] > 340) continue;
        for (const [other, q] of f.avatars.pelvis) {
          const d = Math.hypot(p.x - q.x, p.z - q.z);
          if (other !== id && (!best || d < best.d)) best = { id, d, x: s[0], y: s[1] };
        }
      }
      return best;
    });
    if (target) await page.mouse.click(target.x, target.y);
    try {
      await waitFor(page, () => window.feint.following !== null, undefined, 'a click to follow an avatar', 2000);
      await waitFor(page, () => window.feint.neighbours.count > 0, undefined, 'neighbours to be shown', 15000);
      return page.evaluate(() => window.feint.following);
    } catch (e) {
      if (attempt === 6) throw e;
      await page.keyboard.press('Escape');
    }
  }
}

test('the followed avatar\'s neighbours within 3 m are drawn 2 s ahead; Esc hides them', { skip: skip || false, timeout: 180000 }, async () => {
  const server = await startServer(ROOM_ARGS);
  try {
    const page = await newPage(browser);
    await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=watcher`);
    await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
      && window.feint.room.avatars.size > 0 && window.feint.stats.frames > 5, undefined, 'the spectator to join');
    await waitFor(page, () => [...window.feint.room.avatars.keys()].some((id) => {
      const s = window.feint.screenOf(id);
      return s && s[0] > 20 && s[0] < 620 && s[1] > 20 && s[1] < 340;
    }), undefined, 'an avatar on screen');
    assert.equal(await page.evaluate(() => window.feint.neighbours.visible), false, 'nothing shown before following');
    const id = await followOneWithNeighbours(page);

    // Frame after frame, the overlay shows exactly the avatars near the followed one, 64 boxes each.
    let withNeighbours = 0;
    for (let i = 0; i < 20; ++i) {
      const s = await page.evaluate(sample, { radius: RADIUS_M, max: MAX_SHOWN });
      assert.equal(s.following, id);
      assert.equal(s.followed, id);
      assert.equal(s.visible, true);
      assert.deepEqual([...s.shown].sort((a, b) => a - b), [...s.expected].sort((a, b) => a - b),
        `sample ${i}: neighbours shown ${s.shown}, within ${RADIUS_M} m ${s.expected}`);
      assert.deepEqual(s.shown, s.expected, 'nearest first');
      assert.equal(s.boxes, s.shown.length * TIMES_AHEAD * PARTS);
      if (s.shown.length > 0) ++withNeighbours;
      await page.waitForTimeout(100);
    }
    assert.ok(withNeighbours > 0, 'neighbours shown in some sample');

    await waitFor(page, () => /\nneighbours \d+ \(boxes to 2\.0 s\)$/.test(document.getElementById('tree-panel').textContent),
      undefined, 'the tree panel to count the neighbours', 30000);
    await screenshot(page, 'spectator-neighbours');

    await page.keyboard.press('Escape');
    await waitFor(page, () => window.feint.following === null && window.feint.overlay.tree === null,
      undefined, 'Esc to stop following');
    const gone = await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => {
      const n = window.feint.neighbours;
      resolve({ visible: n.visible, followed: n.followed, boxes: n.boxes, shown: n.shownIds() });
    })));
    assert.deepEqual(gone, { visible: false, followed: null, boxes: 0, shown: [] });
    assert.equal(await page.isHidden('#tree-panel'), true);
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});
