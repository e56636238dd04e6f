// Prints the client's figures (never asserted): frames per second in headless Chromium at
// 640x360 with 50 and 200 avatars (an operator fill), and the JS time per frame to pose 1000
// avatars, both in node (the motion module alone) and in the page (posing + instance upload).
// Run: node test/figures/measure.js   (after building feint-server)
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { MotionLibrary, SegmentTrack, createPose, forwardKinematics } from '../../src/motion.js';
import { launchBrowser, newPage, REPO_DIR, screenshot, startServer, waitFor } from '../browser/harness.js';

const TOKEN = 'figures-token';
// The open field: room for 1000 avatars at the spawn spiral (the arena's 40 m x 40 m is not).
const ROOM = 'open_field_dodge';

function nodePoseFigure(count, frames) {
  const library = new MotionLibrary(JSON.parse(readFileSync(`${REPO_DIR}/scenarios/motions/default.json`, 'utf8')));
  const ids = [...library.clips.keys()];
  const tracks = [];
  for (let i = 0; i < count; ++i) {
    const t = new SegmentTrack();
    const a = ids[i % ids.length];
    const b = ids[(i * 7 + 3) % ids.length];
    t.add(a, 0, i % 40, Math.floor(i / 40), 0.1 * i);
    t.add(b, library.advanceSeconds(a), i % 40, Math.floor(i / 40) + 0.5, 0.1 * i);
    tracks.push(t);
  }
  const pose = createPose();
  const positions = new Float64Array(48);
  const rotations = new Float64Array(64);
  const run = (n) => {
    for (let f = 0; f < n; ++f) {
      const time = 0.2 + f / 60;
      for (const t of tracks) {
        t.poseAt(library, time, pose);
        forwardKinematics(pose, positions, rotations);
      }
    }
  };
  run(20);  // warm up the JIT
  const t0 = performance.now();
  run(frames);
  return (performance.now() - t0) / frames;
}

async function fill(page, n) {
  return page.evaluate(async ({ n, token, room }) => new Promise((resolve, reject) => {
    const ws = new WebSocket(`ws://${location.host}/ws`);
    const timer = setTimeout(() => reject(new Error('no op_ok')), 20000);
    ws.onopen = () => ws.send(JSON.stringify({ type: 'hello', v: 1, role: 'operator', room, token }));
    ws.onmessage = (e) => {
      const m = JSON.parse(e.data);
      if (m.type === 'welcome') ws.send(JSON.stringify({ type: 'op_fill', token, room, n }));
      if (m.type === 'op_ok') {
        clearTimeout(timer);
        ws.close();
        resolve(m);
      }
      if (m.type === 'error') {
        clearTimeout(timer);
        reject(new Error(`${m.code}: ${m.msg}`));
      }
    };
  }), { n, token: TOKEN, room: ROOM });
}

async function browserFigure(browser, server, n, seconds) {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=figures`);
  await waitFor(page, () => window.feint && window.feint.motionsLoaded && window.feint.conn.state === 'joined',
    undefined, 'the page to join');
  const before = await page.evaluate(() => window.feint.room.avatars.size);
  const ok = await fill(page, n);
  const expected = before + (ok.a ? ok.a.length : 0);
  await waitFor(page, (k) => window.feint.room.avatars.size >= k, Math.min(n, expected), `${n} avatars`, 30000);
  await page.waitForTimeout(2000);
  const a = await page.evaluate(() => ({ frames: window.feint.stats.frames, t: performance.now() }));
  await page.waitForTimeout(seconds * 1000);
  const b = await page.evaluate(() => ({
    frames: window.feint.stats.frames, t: performance.now(), pose_ms: window.feint.stats.pose_ms,
    avatars: window.feint.room.avatars.size,
  }));
  await screenshot(page, `figures-${n}-avatars`);
  await page.close();
  return { avatars: b.avatars, fps: (1000 * (b.frames - a.frames)) / (b.t - a.t), pose_ms: b.pose_ms };
}

const nodeMs = nodePoseFigure(1000, 100);
console.log(`node: posing 1000 avatars (segment blend + forward kinematics): ${nodeMs.toFixed(2)} ms per frame`);

// In the page: the client's own AvatarView posing 1000 avatars of synthetic segment streams
// (the server's fill stops short of 1000), boxes, bars and labels included, rendering aside.
async function pagePoseFigure(browser, server, count, frames) {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=figures`);
  await waitFor(page, () => window.feint && window.feint.motionsLoaded, undefined, 'the page to load');
  const ms = await page.evaluate(async ({ count, frames }) => {
    const THREE = await import('three');
    const { AvatarView } = await import('./src/scene.js');
    const { RoomState } = await import('./src/room.js');
    const { MotionLibrary } = await import('./src/motion.js');
    const library = new MotionLibrary(await (await fetch('motions/default.json')).json());
    const ids = [...library.clips.keys()];
    const room = new RoomState();
    const segments = [];
    for (let i = 0; i < count; ++i) {
      const a = ids[i % ids.length];
      const b = ids[(i * 7 + 3) % ids.length];
      segments.push({ avatar: i, clip: a, start_offset_ms: 0, x_m: i % 40, z_m: Math.floor(i / 40), yaw_rad: 0.1 * i });
      segments.push({ avatar: i, clip: b, start_offset_ms: Math.round(1000 * library.advanceSeconds(a)),
        x_m: i % 40, z_m: Math.floor(i / 40) + 0.5, yaw_rad: 0.1 * i });
    }
    room.applyKeyframe({ time_ms: 0, avatars: segments.filter((_, k) => k % 2 === 0).map((s) => ({ avatar: s.avatar, health: 100 })),
      segments, rockets: [], players: [] });
    const view = new AvatarView(new THREE.Scene());
    const camera = new THREE.PerspectiveCamera();
    view.sync(room);
    for (let f = 0; f < 20; ++f) view.update(room, library, 0.2 + f / 60, camera);
    const t0 = performance.now();
    for (let f = 0; f < frames; ++f) view.update(room, library, 0.2 + f / 60, camera);
    return (performance.now() - t0) / frames;
  }, { count, frames });
  await page.close();
  return ms;
}

// A fresh server per crowd size: the fill's spawn spiral starts from the centre every time.
const browser = await launchBrowser();
try {
  for (const n of [50, 200, 1000]) {
    const server = await startServer(['--scenario', ROOM, '--operator-token', TOKEN, '--duration', '600']);
    try {
      if (n === 1000) {
        const ms = await pagePoseFigure(browser, server, 1000, 60);
        console.log(`chromium: AvatarView posing 1000 avatars (pose, FK, 16 box + 2 bar instances each): ${ms.toFixed(2)} ms per frame`);
      }
      const r = await browserFigure(browser, server, n, 5);
      console.log(`chromium 640x360, ${r.avatars} avatars (fill to ${n}): ${r.fps.toFixed(1)} frames/s, ` +
        `JS posing + instance upload ${r.pose_ms.toFixed(2)} ms per frame`);
    } finally {
      await server.stop();
    }
  }
} finally {
  await browser.close();
}
