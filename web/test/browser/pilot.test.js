// A pilot steers its avatar with the keys, relative to a view the mouse turns, in a quiet room
// (open_field_dodge: no launcher), and the page reconnects by itself when the server goes away
// and comes back on its port.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { freePort, launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

const pelvisOf = (page) => page.evaluate(() => window.feint.pelvis(window.feint.avatar));

async function joinAsPilot(page, url) {
  await page.goto(`${url}?room=open_field_dodge&role=pilot&name=driver`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.motionsLoaded
    && window.feint.avatar !== null && window.feint.stats.frames > 5, undefined, 'the pilot to join with an avatar');
}

// Holds a key until the avatar has gone `metres` along the unit ground direction (dx, dz)
// from where it stood when the key went down; returns the distance covered.
async function holdUntil(page, key, dx, dz, metres, timeoutMs) {
  const start = await pelvisOf(page);
  await page.keyboard.down(key);
  const deadline = Date.now() + timeoutMs;
  let along = 0;
  try {
    while (Date.now() < deadline) {
      await page.waitForTimeout(200);
      const p = await pelvisOf(page);
      along = (p[0] - start[0]) * dx + (p[2] - start[2]) * dz;
      if (along >= metres) break;
    }
  } finally {
    await page.keyboard.up(key);
  }
  return along;
}

test('holding a key commands a direction relative to the view and the avatar goes that way', { skip: skip || false }, async () => {
  const server = await startServer(['--scenario', 'open_field_dodge', '--duration', '300']);
  try {
    const page = await newPage(browser);
    await joinAsPilot(page, server.url);
    const yaw = await page.evaluate(() => window.feint.viewYaw());
    // View yaw y: forward (sin y, cos y), left (cos y, -sin y) on (x, z).
    const left = [Math.cos(yaw), -Math.sin(yaw)];
    const goneLeft = await holdUntil(page, 'KeyA', left[0], left[1], 1.5, 15000);
    assert.ok(goneLeft >= 1.5, `holding A (left) moved the avatar ${goneLeft.toFixed(2)} m to the left`);
    assert.equal(await page.evaluate(() => window.feint.stats.last_command), 'none');
    const goneRight = await holdUntil(page, 'ArrowRight', -left[0], -left[1], 1.5, 15000);
    assert.ok(goneRight >= 1.5, `holding the right arrow moved the avatar ${goneRight.toFixed(2)} m to the right`);
    const sent = await page.evaluate(() => window.feint.stats.commands_sent);
    assert.ok(sent >= 4, `only ${sent} commands sent`);
    await screenshot(page, 'pilot');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

test('dragging turns the view, a held W goes along it, the HUD names the avatar and the command', { skip: skip || false }, async () => {
  const server = await startServer(['--scenario', 'open_field_dodge', '--duration', '300']);
  try {
    const page = await newPage(browser);
    await joinAsPilot(page, server.url);
    const avatar = await page.evaluate(() => window.feint.avatar);
    const hudIs = (text, what) => waitFor(page, (t) => document.getElementById('hud-extra').textContent === t, text, what);
    await hudIs(`avatar #${avatar}, command none`, 'the HUD to name our avatar');
    const yaw0 = await page.evaluate(() => window.feint.viewYaw());
    // 600 px at 2.5 mrad/px: about 1.5 rad, so the old forward would barely count along the new.
    await page.mouse.move(20, 180);
    await page.mouse.down();
    await page.mouse.move(620, 180, { steps: 20 });
    await page.mouse.up();
    await waitFor(page, (y0) => {
      const d = window.feint.viewYaw() - y0;
      return Math.abs(Math.atan2(Math.sin(d), Math.cos(d))) > 1.2;
    }, yaw0, 'the drag to turn the view');
    const yaw = await page.evaluate(() => window.feint.viewYaw());
    const start = await pelvisOf(page);
    await page.keyboard.down('KeyW');
    try {
      await hudIs(`avatar #${avatar}, command forward`, 'the HUD to show the held command');
      // View yaw y: forward is (sin y, cos y) on (x, z).
      await waitFor(page, ({ p0, dx, dz }) => {
        const p = window.feint.pelvis(window.feint.avatar);
        return (p[0] - p0[0]) * dx + (p[2] - p0[2]) * dz >= 1.5;
      }, { p0: start, dx: Math.sin(yaw), dz: Math.cos(yaw) }, 'the avatar to go 1.5 m along the turned view', 15000);
    } finally {
      await page.keyboard.up('KeyW');
    }
    await hudIs(`avatar #${avatar}, command none`, 'the HUD to show the released command');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await server.stop();
  }
});

test('killing and restarting the server: a banner, then the page rejoins by itself as a pilot', { skip: skip || false }, async () => {
  const port = await freePort();
  let server = await startServer(['--scenario', 'open_field_dodge', '--duration', '300'], { port });
  try {
    const page = await newPage(browser);
    await joinAsPilot(page, server.url);
    const avatarBefore = await page.evaluate(() => window.feint.avatar);
    const sentBefore = await page.evaluate(() => window.feint.stats.commands_sent);
    await server.stop('SIGKILL');
    await waitFor(page, () => window.feint.conn.state === 'reconnecting', undefined, 'the page to notice the loss');
    await page.waitForSelector('#banner:not([hidden])');
    assert.match(await page.textContent('#banner'), /Connection lost, reconnecting/);
    await screenshot(page, 'reconnect-banner');
    server = await startServer(['--scenario', 'open_field_dodge', '--duration', '300'], { port });
    await waitFor(page, () => window.feint.conn.state === 'joined' && window.feint.conn.joins === 2,
      undefined, 'the page to rejoin', 30000);
    const after = await page.evaluate(() => ({ role: window.feint.conn.welcome.role, avatar: window.feint.avatar }));
    assert.equal(after.role, 'pilot');
    assert.equal(after.avatar, avatarBefore);
    // On each welcome the pilot tells the server its command (none here) again.
    await waitFor(page, (n) => window.feint.stats.commands_sent > n, sentBefore, 'the command re-sent after the rejoin');
    assert.equal(await page.isHidden('#banner'), true);
    await page.close();
  } finally {
    await server.stop();
  }
});
