// The lab page's reading of result files (src/labResults.js), on the fixtures and on bad input.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { ResultError, chartName, readIndex, readResult, resultFile, valueRange } from '../../src/labResults.js';

const fixture = (name) => JSON.parse(readFileSync(new URL(`../fixtures/results/${name}.json`, import.meta.url), 'utf8'));

test('the fixture index lists the fixture experiments and their graphs', () => {
  assert.deepEqual(readIndex(fixture('index')), [
    { name: 'max_rockets', graphs: ['thesis'] },
    { name: 'rocket_speed', graphs: ['thesis', 'warps'] },
    { name: 'analysis_methods', graphs: ['thesis'] },
  ]);
});

test('an index without "graphs" has every experiment on the thesis\' graph only', () => {
  assert.deepEqual(readIndex({ experiments: ['fig6_21', 'fig6_15'] }), [
    { name: 'fig6_21', graphs: ['thesis'] },
    { name: 'fig6_15', graphs: ['thesis'] },
  ]);
  const some = readIndex({ experiments: ['fig6_21', 'fig6_15'], graphs: { fig6_21: ['thesis', 'warps', 'exits'] } });
  assert.deepEqual(some.map((e) => e.graphs), [['thesis', 'warps', 'exits'], ['thesis']]);
});

test('a result file is NAME.json on the thesis\' graph and NAME.GRAPH.json on another', () => {
  assert.equal(resultFile('fig6_21', 'thesis'), 'fig6_21.json');
  assert.equal(resultFile('fig6_21', 'warps'), 'fig6_21.warps.json');
  assert.equal(chartName('fig6_21', 'thesis'), 'fig6_21');
  assert.equal(chartName('fig6_21', 'exits'), 'fig6_21.exits');
});

test('bad "graphs" values are refused naming the file and the field', () => {
  const index = (graphs) => ({ experiments: ['fig6_21', 'fig6_15'], graphs });
  const refused = (graphs, field, what) => assert.throws(() => readIndex(index(graphs), 'index.json'),
    (e) => e instanceof ResultError && e.message === `index.json: field '${field}': ${what}`);
  refused({ fig6_21: 'warps' }, 'graphs/fig6_21', 'expected a list of graph names');
  refused({ fig6_21: [] }, 'graphs/fig6_21', 'expected a list of graph names');
  refused({ fig6_21: ['thesis', 'bumpy'] }, 'graphs/fig6_21/1', 'expected one of thesis, warps, exits');
  refused({ fig6_21: ['warps', 'warps'] }, 'graphs/fig6_21/1', 'warps is listed twice');
  refused({ fig6_99: ['thesis'] }, 'graphs/fig6_99', 'not an experiment of the index');
  refused(['thesis', 'warps'], 'graphs', 'expected an object of experiment name: [graph names]');
});

test('a file off another graph is refused by its "motion_graph"; one without it is read', () => {
  const warps = fixture('rocket_speed.warps');
  assert.equal(readResult(warps, 'rocket_speed.warps.json', 'warps').series[0].points.length, 5);
  assert.throws(() => readResult(warps, 'rocket_speed.json', 'thesis'), /rocket_speed\.json: field 'motion_graph'/);
  assert.equal(readResult(fixture('rocket_speed'), 'rocket_speed.json', 'thesis').name, 'rocket_speed');
});

test('charts side by side share the range of all their values and the thesis\' numbers', () => {
  const results = [fixture('rocket_speed'), fixture('rocket_speed.warps')].map((d) => readResult(d, 'r.json'));
  const [lo, hi] = valueRange(results);
  assert.equal(lo, 0);
  assert.ok(Math.abs(hi - 48) < 1e-9, `hi ${hi}: the warps file's top 95% bound, in percent`);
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
