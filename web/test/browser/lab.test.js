// The lab page draws one chart per experiment listed in the results index (fixtures here).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, missingPrerequisite, newPage, screenshot, startServer, waitFor } from './harness.js';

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
  assert.equal(inks.length, 3);
  for (const ink of inks) {
    assert.ok(ink.inked > 1000 && ink.colours > 5, `a chart looks empty: ${JSON.stringify(ink)}`);
  }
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
