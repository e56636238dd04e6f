// A pilot steers its avatar with the keys, in a quiet room (open_field_dodge: no launcher),
// and the page reconnects by itself when the server goes away and comes back on its port.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:net';
import { launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
let browser;

before(async () => {
  if (!skip) browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

const freePort = () => new Promise((resolve, reject) => {
  const s = createServer();
  s.once('error', reject);
  s.listen(0, '127.0.0.1', () => {
    const { port } = s.address();
    s.close(() => resolve(port));
  });
});

const pelvisOf = (page) => page.evaluate(() => window.feint.pelvis(window.feint.avatar));

async function joinAsPilot(page, url) {
  await page.goto(`${url}?room=open_field_dodge&role=pilot&name=driver`);
  await waitFor(page, () => window.feint && window.feint.conn.state === 'joined' && window.feint.libraryLoaded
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

test('killing and restarting the server: a banner, then the page rejoins by itself as a pilot', { skip: skip || false }, async () => {
  const port = await freePort();
  let server = await startServer(['--scenario', 'open_field_dodge', '--duration', '300'], { port });
  try {
    const page = await newPage(browser);
    await joinAsPilot(page, server.url);
    const avatarBefore = await page.evaluate(() => window.feint.avatar);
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
    assert.equal(await page.isHidden('#banner'), true);
    await page.close();
  } finally {
    await server.stop();
  }
});
