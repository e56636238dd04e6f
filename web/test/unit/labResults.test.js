// The lab page's reading of result files (src/labResults.js), on the fixtures and on bad input.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { ResultError, readIndex, readResult } from '../../src/labResults.js';

const fixture = (name) => JSON.parse(readFileSync(new URL(`../fixtures/results/${name}.json`, import.meta.url), 'utf8'));

test('the fixture index lists the fixture experiments', () => {
  assert.deepEqual(readIndex(fixture('index')), ['max_rockets', 'rocket_speed', 'analysis_methods']);
});

test('a result with an explicit swept field gives one measured and one thesis series', () => {
  const r = readResult(fixture('max_rockets'), 'max_rockets.json');
  assert.equal(r.x, 'max_alive');
  assert.equal(r.metric, 'hit_rate');
  assert.equal(r.percent, true);
  assert.equal(r.series.length, 1);
  assert.deepEqual(r.series[0].points.map((p) => p.x), [5, 10, 15, 20]);
  assert.deepEqual(r.series[0].points[0], { x: 5, mean: 0.061, lo: 0.048, hi: 0.074, n: 1200 });
  assert.deepEqual(r.thesis[0].points.map((p) => p.mean), [0.0562, 0.0914, 0.1462, 0.1623]);
});

test('without "x" the first numeric field of the first row is the swept one', () => {
  const r = readResult(fixture('rocket_speed'), 'rocket_speed.json');
  assert.equal(r.x, 'speed_mps');
  assert.equal(r.series[0].points.length, 5);
});

test('rows group into series by the field named in "series"', () => {
  const r = readResult(fixture('analysis_methods'), 'analysis_methods.json');
  assert.deepEqual(r.series.map((s) => s.label), ['best_path', 'best_subtree', 'greedy']);
  assert.deepEqual(r.thesis.map((s) => s.label), ['greedy']);
});

test('bad result files are refused naming the file and the field', () => {
  const bad = fixture('max_rockets');
  bad.rows[2].hit_rate.ci95 = [0.2, 0.1];
  assert.throws(() => readResult(bad, 'x.json'), (e) => e instanceof ResultError && /x\.json: field 'rows\/2\/hit_rate\/ci95'/.test(e.message));
  const missing = fixture('max_rockets');
  delete missing.rows[1].hit_rate;
  assert.throws(() => readResult(missing, 'y.json'), /y\.json: field 'rows\/1\/hit_rate': missing/);
  assert.throws(() => readResult({ name: 'z', rows: [] }, 'z.json'), /z\.json: field 'rows'/);
  assert.throws(() => readIndex({ experiments: ['ok', '../etc'] }, 'index.json'), /field 'experiments\/1'/);
});
