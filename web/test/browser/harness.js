// Shared by the browser tests and the figures script: starts the real feint-server binary on a
// port (0: a free one, read from its "serving ... at http://HOST:PORT/" line), drives the
// system's Chromium through playwright-core, and measures screenshots.

import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { encodeApng } from './apng.js';

const webDir = fileURLToPath(new URL('../../', import.meta.url));
/** The repository root. */
export const REPO_DIR = path.resolve(webDir, '..');
/** The server binary (FEINT_SERVER_BIN overrides). */
export const SERVER_BIN = process.env.FEINT_SERVER_BIN || path.join(REPO_DIR, 'build/bin/feint-server');
/** The bot binary (FEINT_BOT_BIN overrides; by default the one beside the server binary). */
export const BOT_BIN = process.env.FEINT_BOT_BIN || path.join(path.dirname(SERVER_BIN), 'feint-bot');
/** Room files of the web tests (feint-server --scenario FILE). */
export const ROOMS_DIR = path.join(webDir, 'test/fixtures/rooms');
/** Where screenshots go (FEINT_WEB_ARTIFACTS overrides). */
export const ARTIFACTS_DIR = process.env.FEINT_WEB_ARTIFACTS || path.join(REPO_DIR, 'build/web-artifacts');
/** The browser (FEINT_CHROMIUM overrides). */
export const CHROMIUM = process.env.FEINT_CHROMIUM || '/usr/bin/chromium';
/** Viewport of every test. */
export const VIEWPORT = Object.freeze({ width: 640, height: 360 });

/** The line a sanitizer ends its report with (a server built with ASan, UBSan or TSan). */
export const SANITIZER_REPORT = /(ERROR|WARNING|SUMMARY): [A-Za-z]+Sanitizer/;

/** Why the browser tests cannot run here, or '' when they can. */
export function missingPrerequisite() {
  if (!existsSync(SERVER_BIN)) return `no server binary at ${SERVER_BIN} (build it first)`;
  if (!existsSync(CHROMIUM)) return `no Chromium at ${CHROMIUM}`;
  return '';
}

/** A TCP port free on 127.0.0.1 now (for a server that must come back on the same port). */
export function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

/**
 * Starts feint-server with extra arguments; resolves {url, port, proc, stop()} once it prints
 * its URL line. Rejects (with its output) if it exits or stays silent for 20 s. stop() resolves
 * with the exit code once the output is complete, and rejects if the output holds a sanitizer
 * report.
 */
export function startServer(args = [], { port = 0 } = {}) {
  return new Promise((resolve, reject) => {
    const proc = spawn(SERVER_BIN, ['--port', String(port), ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let done = false;
    let closed = false;
    // 'close' comes after the exit and the end of both output streams.
    const ended = new Promise((res) => proc.once('close', (code) => {
      closed = true;
      res(code);
    }));
    const timer = setTimeout(() => {
      if (done) return;
      done = true;
      proc.kill('SIGKILL');
      reject(new Error(`feint-server printed no URL within 20 s:\n${out}`));
    }, 20000);
    const onData = (chunk) => {
      out += chunk;
      const m = /serving room \S+ at http:\/\/([\d.]+):(\d+)\//.exec(out);
      if (m && !done) {
        done = true;
        clearTimeout(timer);
        const stop = async (signal = 'SIGTERM') => {
          if (!closed && proc.exitCode === null && proc.signalCode === null) proc.kill(signal);
          const code = await ended;
          if (SANITIZER_REPORT.test(out)) throw new Error(`feint-server reported:\n${out}`);
          return code;
        };
        resolve({ url: `http://${m[1]}:${m[2]}/`, port: Number(m[2]), proc, stop, output: () => out });
      }
    };
    proc.stdout.on('data', onData);
    proc.stderr.on('data', (chunk) => {
      out += chunk;
    });
    proc.on('exit', (code) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      reject(new Error(`feint-server exited (${code}) before serving:\n${out}`));
    });
  });
}

/** The path of the web tests' room file NAME (test/fixtures/rooms/NAME.json). */
export function roomFile(name) {
  return path.join(ROOMS_DIR, `${name}.json`);
}

/**
 * Starts feint-bot (BOT_BIN) with its mode and flags; returns {proc, output(), stop()}: stop()
 * ends it (SIGTERM) and resolves with its exit code once its output is complete, and rejects if
 * the output holds a sanitizer report.
 */
export function startBot(args) {
  const proc = spawn(BOT_BIN, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  proc.stdout.on('data', (chunk) => {
    out += chunk;
  });
  proc.stderr.on('data', (chunk) => {
    out += chunk;
  });
  const ended = new Promise((res) => proc.once('close', (code, signal) => res(code ?? signal)));
  return {
    proc,
    output: () => out,
    async stop() {
      if (proc.exitCode === null && proc.signalCode === null) proc.kill('SIGTERM');
      const code = await ended;
      if (SANITIZER_REPORT.test(out)) throw new Error(`feint-bot reported:\n${out}`);
      return code;
    },
  };
}

/** Launches headless Chromium with WebGL on SwiftShader. */
export function launchBrowser() {
  const args = [
    '--disable-background-networking', '--disable-component-update', '--no-first-run',
    '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-timer-throttling', '--disable-renderer-backgrounding',
  ];
  if (typeof process.getuid === 'function' && process.getuid() === 0) args.push('--no-sandbox');
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args });
}

/** A new page at the viewport size, collecting console errors and page errors. */
export async function newPage(browser) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(String(e)));
  page.on('console', (m) => {
    if (m.type() === 'error') page.errors.push(m.text());
  });
  return page;
}

/** Waits until fn (evaluated in the page) is truthy; throws with `what` after timeoutMs. */
export async function waitFor(page, fn, arg, what, timeoutMs = 15000) {
  try {
    await page.waitForFunction(fn, arg, { timeout: timeoutMs, polling: 100 });
  } catch (e) {
    throw new Error(`timed out waiting for ${what}; page errors: ${JSON.stringify(page.errors)}`);
  }
}

/** Avatars an operator fill adds at a time (see operatorFill). */
export const FILL_STEP = 250;

/**
 * Fills a room to n avatars through an operator connection opened from the page (the server
 * started with --operator-token token), FILL_STEP avatars at a time, each step once the page
 * holds the avatars of the one before: the server announces a fill's avatars in one events
 * message, with one segment each, and a message of more than 1024 segments breaks the
 * protocol's limit, so the page would drop it whole. Resolves with the avatars spawned.
 */
export async function operatorFill(page, room, token, n) {
  const spawned = [];
  let target = await page.evaluate(() => window.feint.room.avatars.size);
  while (target < n) {
    target = Math.min(n, target + FILL_STEP);
    const ok = await page.evaluate(async ({ n, token, room }) => new Promise((resolve, reject) => {
      const ws = new WebSocket(`ws://${location.host}/ws`);
      const timer = setTimeout(() => reject(new Error('no op_ok within 20 s')), 20000);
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
    }), { n: target, token, room });
    spawned.push(...(ok.a ?? []));
    if (!ok.a?.length) break;  // the scene has no room for more
    await waitFor(page, (ids) => ids.every((id) => window.feint.room.avatars.has(id)), ok.a,
      `the page to hold the ${ok.a.length} avatars of a fill`, 30000);
  }
  return spawned;
}

/** Saves a screenshot under the artefacts folder; returns the PNG bytes. */
export async function screenshot(page, name) {
  mkdirSync(ARTIFACTS_DIR, { recursive: true });
  const png = await page.screenshot({ type: 'png' });
  writeFileSync(path.join(ARTIFACTS_DIR, `${name}.png`), png);
  return png;
}

/**
 * Saves an animated capture (APNG, test/browser/apng.js) of `frames` screenshots taken
 * `intervalMs` apart (of the page's `clip` region, if given) under the artefacts folder as
 * NAME.png; returns its bytes.
 */
export async function captureAnimation(page, name, frames, intervalMs, clip = undefined) {
  const shots = [];
  for (let i = 0; i < frames; ++i) {
    const started = Date.now();
    shots.push(await page.screenshot({ type: 'png', clip }));
    // Paced on the wall clock, as the page plays: the capture shows the motion at its speed.
    const left = intervalMs - (Date.now() - started);
    if (left > 0) await page.waitForTimeout(left);
  }
  mkdirSync(ARTIFACTS_DIR, { recursive: true });
  const apng = encodeApng(shots, intervalMs);
  writeFileSync(path.join(ARTIFACTS_DIR, `${name}.png`), apng);
  return apng;
}

/** Distinct colours in a PNG, counted by the page's own image decoder (quantised to 4 bits). */
export async function distinctColours(page, png) {
  return page.evaluate(async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = canvas.getContext('2d');
    g.drawImage(bitmap, 0, 0);
    const data = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const seen = new Set();
    for (let i = 0; i < data.length; i += 4) seen.add(((data[i] >> 4) << 8) | ((data[i + 1] >> 4) << 4) | (data[i + 2] >> 4));
    return seen.size;
  }, png.toString('base64'));
}

/** Reads one counter of the server's /metrics (summed over the label sets that match). */
export async function metric(baseUrl, name, labelFilter = '') {
  const text = await (await fetch(`${baseUrl}metrics`)).text();
  let sum = 0;
  let found = false;
  for (const line of text.split('\n')) {
    if (!line.startsWith(name) || line.startsWith('#')) continue;
    const rest = line.slice(name.length);
    if (rest[0] !== '{' && rest[0] !== ' ') continue;
    if (labelFilter && !rest.includes(labelFilter)) continue;
    sum += Number(line.trim().split(/\s+/).pop());
    found = true;
  }
  return found ? sum : NaN;
}

/** Writes a small text artefact (logs of a failing run). */
export function writeArtefact(name, text) {
  mkdirSync(ARTIFACTS_DIR, { recursive: true });
  writeFileSync(path.join(ARTIFACTS_DIR, name), text);
}
