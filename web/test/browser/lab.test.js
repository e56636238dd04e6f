// The lab page draws one chart per experiment listed in the results index (fixtures here), and
// one per motion graph side by side for an experiment run on several (rocket_speed: thesis, warps).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { VIEWPORT, launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor } from './harness.js';

const skip = missingPrerequisite();
let server;
let browser;

before(async () => {
  if (skip) return;
  server = await startServer(['--scenario', 'open_field_dodge', '--duration', '120']);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

test('the lab page charts every experiment of the index beside the thesis', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}lab.html?results=test/fixtures/results/`);
  await waitFor(page, () => window.feintLab && window.feintLab.done, undefined, 'the lab page to finish');
  const lab = await page.evaluate(() => window.feintLab);
  assert.deepEqual(lab.errors, []);
  assert.deepEqual(lab.drawn, ['max_rockets', 'rocket_speed', 'analysis_methods']);
  assert.deepEqual(lab.charts, ['max_rockets', 'rocket_speed', 'rocket_speed.warps', 'analysis_methods']);
  // Each chart canvas holds drawn pixels of several colours (lines, bands, axes).
  const inks = await page.evaluate(() => [...document.querySelectorAll('.experiment canvas')].map((c) => {
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let inked = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] === 0) continue;
      ++inked;
      colours.add((data[i] >> 4) * 256 + (data[i + 1] >> 4) * 16 + (data[i + 2] >> 4));
    }
    return { inked, colours: colours.size };
  }));
  assert.equal(inks.length, 4);
  for (const ink of inks) {
    assert.ok(ink.inked > 1000 && ink.colours > 5, `a chart looks empty: ${JSON.stringify(ink)}`);
  }
  // rocket_speed's two charts share a row at the tests' viewport, the warps one right of the
  // thesis' one, titled by their graph, on one y range (the warps run's 48% sets it for both).
  // The charts resize their canvases when their cards are laid out (a resize observer, later on
  // a slow machine): wait for that before measuring.
  await waitFor(page, () => {
    const [a, b] = ['rocket_speed', 'rocket_speed.warps'].map((id) =>
      document.querySelector(`.experiment [data-chart="${id}"] canvas`).getBoundingClientRect());
    return b.left > a.right;
  }, undefined, "rocket_speed's two charts to be laid out side by side");
  const pair = await page.evaluate(() => ['rocket_speed', 'rocket_speed.warps'].map((id) => {
    const card = document.querySelector(`.experiment [data-chart="${id}"]`);
    const box = card.querySelector('canvas').getBoundingClientRect();
    return { title: card.querySelector('h2').textContent, top: box.top, left: box.left, right: box.right, width: box.width };
  }));
  assert.equal(page.viewportSize().width, VIEWPORT.width);
  assert.ok(Math.abs(pair[0].top - pair[1].top) <= 4, `not on one row: ${JSON.stringify(pair)}`);
  assert.ok(pair[1].left > pair[0].right, `not side by side: ${JSON.stringify(pair)}`);
  assert.ok(pair[0].width > 200 && pair[1].width > 200, `charts too narrow: ${JSON.stringify(pair)}`);
  assert.match(pair[0].title, /^Experiment 2 \(6\.3\.3\) B: .*: thesis' graph$/);
  assert.match(pair[1].title, /^Experiment 2 \(6\.3\.3\) B: .*: warps graph \(bounded warps\)$/);
  assert.deepEqual(lab.yRanges['rocket_speed'], lab.yRanges['rocket_speed.warps']);
  assert.ok(lab.yRanges['rocket_speed'][1] >= 48, `y range ${lab.yRanges['rocket_speed']} misses the warps run's 48%`);
  // Every chart draws the thesis' numbers, dashed, with ours (all the fixtures have some).
  const thesisLines = await page.evaluate(() => [...document.querySelectorAll('.experiment canvas')].map((c) =>
    window.Chart.getChart(c).data.datasets.filter((d) => d.label.startsWith('thesis') && d.borderDash).length));
  assert.deepEqual(thesisLines, [1, 1, 1, 1]);
  await screenshot(page, 'lab');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the lab page says so when there are no results', { skip: skip || false }, async () => {
  const page = await newPage(browser);
  await page.goto(`${server.url}lab.html?results=test/fixtures/absent/`);
  await waitFor(page, () => window.feintLab && window.feintLab.done, undefined, 'the lab page to finish');
  assert.match(await page.textContent('#status'), /no lab results: .*index\.json: HTTP 404/);
  await page.close();
});
