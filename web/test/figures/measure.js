// Prints the client's figures (never asserted): frames per second in headless Chromium at
// 640x360 with 50, 200 and 1000 avatars (operator fills), with the draw calls of a frame and the
// avatars drawn, and the JS time per frame to pose 1000 avatars, both in node (the motion module
// alone, every avatar every frame) and in the page (the AvatarView: posing by the far-posing
// rule, pose texture written).
// Run: node test/figures/measure.js   (after building feint-server); FEINT_FIGURES_AVATARS=200,1000
// measures only those crowd sizes.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { MotionLibrary, SegmentTrack, createPose, forwardKinematics } from '../../src/motion.js';
import {
  launchBrowser, newPage, operatorFill, REPO_DIR, screenshot, startServer, waitFor,
} from '../browser/harness.js';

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

// Counts the page's WebGL draws of each frame: calls, and the draws SwiftShader runs for them
// (one per instance of an instanced call).
function countDraws() {
  const c = { calls: 0, draws: 0, frame: { calls: 0, draws: 0 } };
  window.glDraws = c;
  const P = WebGL2RenderingContext.prototype;
  for (const [name, instances] of [['drawArrays', -1], ['drawElements', -1], ['drawArraysInstanced', 3], ['drawElementsInstanced', 4]]) {
    const f = P[name];
    P[name] = function draw(...args) {
      c.calls += 1;
      c.draws += instances < 0 ? 1 : args[instances];
      return f.apply(this, args);
    };
  }
  const tick = () => {
    c.frame = { calls: c.calls, draws: c.draws };
    c.calls = 0;
    c.draws = 0;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

async function browserFigure(browser, server, n, seconds) {
  const page = await newPage(browser);
  await page.addInitScript(countDraws);
  await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=figures`);
  await waitFor(page, () => window.feint && window.feint.motionsLoaded && window.feint.conn.state === 'joined',
    undefined, 'the page to join');
  await operatorFill(page, ROOM, TOKEN, n);
  await waitFor(page, (k) => window.feint.room.avatars.size >= k, n, `${n} avatars`, 30000);
  await page.waitForTimeout(2000);  // let the frame rate settle after the fill
  const a = await page.evaluate(() => ({ frames: window.feint.stats.frames, t: performance.now() }));
  await page.waitForTimeout(seconds * 1000);
  const b = await page.evaluate(() => ({
    frames: window.feint.stats.frames, t: performance.now(), pose_ms: window.feint.stats.pose_ms,
    avatars: window.feint.room.avatars.size, drawn: window.feint.avatarsDrawn, gl: window.glDraws.frame,
    inView: window.feint.avatars.inView, levels: Array.from(window.feint.avatars.levels ?? []),
    reaches: Array.from(window.feint.avatars.reaches ?? []),
  }));
  await screenshot(page, `figures-${n}-avatars`);
  await page.close();
  return {
    avatars: b.avatars, fps: (1000 * (b.frames - a.frames)) / (b.t - a.t), pose_ms: b.pose_ms, gl: b.gl, drawn: b.drawn,
    inView: b.inView, levels: b.levels, reaches: b.reaches,
  };
}

const nodeMs = nodePoseFigure(1000, 100);
console.log(`node: posing 1000 avatars (segment blend + forward kinematics): ${nodeMs.toFixed(2)} ms per frame`);

// In the page: the client's own AvatarView posing 1000 avatars of synthetic segment streams,
// placed as the server's fill places them (a golden-angle spiral from the centre), seen from
// the room's first camera spot (0, 1.7, 30) as a spectator first sees them; rendering aside.
async function pagePoseFigure(browser, server, count, frames) {
  const page = await newPage(browser);
  await page.goto(`${server.url}?room=${ROOM}&role=spectator&name=figures`);
  await waitFor(page, () => window.feint && window.feint.motionsLoaded, undefined, 'the page to load');
  const r = await page.evaluate(async ({ count, frames }) => {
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
      const d = 1.5 * Math.sqrt(i + 1);
      const x = d * Math.cos(i * 2.39996);
      const z = d * Math.sin(i * 2.39996);
      segments.push({ avatar: i, clip: a, start_offset_ms: 0, x_m: x, z_m: z, yaw_rad: 0.1 * i });
      segments.push({ avatar: i, clip: b, start_offset_ms: Math.round(1000 * library.advanceSeconds(a)),
        x_m: x, z_m: z + 0.5, yaw_rad: 0.1 * i });
    }
    room.applyKeyframe({ time_ms: 0, avatars: segments.filter((_, k) => k % 2 === 0).map((s) => ({ avatar: s.avatar, health: 100 })),
      segments, rockets: [], players: [] });
    const view = new AvatarView(new THREE.Scene());
    const camera = new THREE.PerspectiveCamera();
    camera.position.set(0, 1.7, 30);
    camera.lookAt(0, 1, 0);
    view.sync(room);
    // Warm up until the JIT has optimised the posing code: a page poses every frame for as long
    // as it is open, so the steady state is the figure (a short warm-up doubles it).
    for (let f = 0; f < 300; ++f) view.update(room, library, 0.2 + f / 60, camera);
    let posed = 0;
    const t0 = performance.now();
    for (let f = 0; f < frames; ++f) {
      view.update(room, library, 0.2 + f / 60, camera);
      posed += view.posed ?? count;
    }
    return { ms: (performance.now() - t0) / frames, posed: posed / frames };
  }, { count, frames });
  await page.close();
  return r;
}

// A fresh server per crowd size: the fill's spawn spiral starts from the centre every time.
const browser = await launchBrowser();
try {
  const counts = (process.env.FEINT_FIGURES_AVATARS ?? '50,200,1000').split(',').map(Number);
  for (const n of counts) {
    const server = await startServer(['--scenario', ROOM, '--operator-token', TOKEN, '--duration', '600']);
    try {
      if (n === 1000) {
        const p = await pagePoseFigure(browser, server, 1000, 600);
        console.log(`chromium: AvatarView posing 1000 avatars: ${p.ms.toFixed(2)} ms per frame ` +
          `(${p.posed.toFixed(0)} posed per frame on average)`);
      }
      const r = await browserFigure(browser, server, n, 5);
      console.log(`chromium 640x360, ${r.avatars} avatars (fill to ${n}, ${r.drawn ?? '?'} drawn): ` +
        `${r.fps.toFixed(1)} frames/s, ${r.inView ?? '?'} in view (by level of detail ${r.levels.join(' / ')}, from ${r.reaches.join(' and ')} m), ` +
        ` ${r.gl.calls} WebGL draw calls a frame (${r.gl.draws} draws in SwiftShader), ` +
        `JS posing ${r.pose_ms.toFixed(2)} ms per frame`);
    } finally {
      await server.stop();
    }
  }
} finally {
  await browser.close();
}
