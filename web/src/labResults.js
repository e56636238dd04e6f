// The lab's result files, as the lab page reads them (format: web/README.md, "Lab results"):
// validation and the series one chart draws. No DOM here, so node tests can run it.

/** Default metric of a result file. */
export const DEFAULT_METRIC = 'hit_rate';

const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);

/** The error of a result file the page cannot draw; names the file and the field. */
export class ResultError extends Error {}

const fail = (file, field, what) => {
  throw new ResultError(`${file}: field '${field}': ${what}`);
};

/** A metric value: a number, or {mean, ci95?: [lo, hi], n?}; returns {mean, lo, hi, n}. */
function readValue(v, file, field) {
  if (typeof v === 'number' && Number.isFinite(v)) return { mean: v, lo: v, hi: v, n: undefined };
  if (!isObject(v) || typeof v.mean !== 'number' || !Number.isFinite(v.mean)) {
    fail(file, field, 'expected a number or {mean, ci95: [lo, hi], n}');
  }
  let lo = v.mean;
  let hi = v.mean;
  if (v.ci95 !== undefined) {
    if (!Array.isArray(v.ci95) || v.ci95.length !== 2 || !v.ci95.every(Number.isFinite) || v.ci95[0] > v.ci95[1]) {
      fail(file, `${field}/ci95`, 'expected [lo, hi] with lo <= hi');
    }
    [lo, hi] = v.ci95;
  }
  if (v.n !== undefined && !(Number.isInteger(v.n) && v.n >= 0)) fail(file, `${field}/n`, 'expected a count');
  return { mean: v.mean, lo, hi, n: v.n };
}

/** The motion graphs an experiment may have been run on, each with what its chart's title says. */
export const GRAPHS = Object.freeze({
  thesis: "thesis' graph",
  warps: 'warps graph (bounded warps)',
  exits: 'exits graph (transitions inside clips)',
});

/** The graph of an experiment the index does not say otherwise of. */
export const DEFAULT_GRAPH = 'thesis';

/** The result file of experiment `name` run on `graph`: NAME.json for the thesis' graph, else NAME.GRAPH.json. */
export function resultFile(name, graph = DEFAULT_GRAPH) {
  return graph === DEFAULT_GRAPH ? `${name}.json` : `${name}.${graph}.json`;
}

/** What the page calls one chart: NAME for the thesis' graph, else NAME.GRAPH. */
export function chartName(name, graph = DEFAULT_GRAPH) {
  return graph === DEFAULT_GRAPH ? name : `${name}.${graph}`;
}

/** One experiment's entry of the index's optional `graphs`: a list of distinct graph names. */
function readGraphs(list, file, field) {
  if (!Array.isArray(list) || list.length === 0) fail(file, field, 'expected a list of graph names');
  list.forEach((graph, i) => {
    if (!Object.hasOwn(GRAPHS, graph)) fail(file, `${field}/${i}`, `expected one of ${Object.keys(GRAPHS).join(', ')}`);
    if (list.indexOf(graph) !== i) fail(file, `${field}/${i}`, `${graph} is listed twice`);
  });
  return list.slice();
}

/**
 * Validates index.json: {experiments: [names], graphs?: {name: [graph names]}}; returns
 * [{name, graphs}] in the index's order. An experiment the optional `graphs` does not list was
 * run on the thesis' graph only.
 */
export function readIndex(doc, file = 'index.json') {
  if (!isObject(doc) || !Array.isArray(doc.experiments)) fail(file, 'experiments', 'expected a list of names');
  doc.experiments.forEach((name, i) => {
    if (typeof name !== 'string' || !/^[A-Za-z0-9_.-]{1,64}$/.test(name)) {
      fail(file, `experiments/${i}`, 'expected a name of [A-Za-z0-9_.-]');
    }
  });
  const graphs = doc.graphs ?? {};
  if (!isObject(graphs)) fail(file, 'graphs', 'expected an object of experiment name: [graph names]');
  for (const name of Object.keys(graphs)) {
    if (!doc.experiments.includes(name)) fail(file, `graphs/${name}`, 'not an experiment of the index');
  }
  return doc.experiments.map((name) => ({
    name,
    graphs: Object.hasOwn(graphs, name) ? readGraphs(graphs[name], file, `graphs/${name}`) : [DEFAULT_GRAPH],
  }));
}

/**
 * Validates one result document and returns what its chart draws: {name, title, x, metric,
 * unit, percent, series: [{label, points: [{x, mean, lo, hi, n}]}], thesis: [{label, points}]}.
 * The swept parameter is `x` if given, else the first numeric field of the first row that is
 * not the metric; rows may be grouped into series by a string field named in `series`.
 * With `graph` given, a file that names another graph in its `motion_graph` is refused.
 */
export function readResult(doc, file, graph) {
  if (!isObject(doc)) fail(file, '', 'expected an object');
  if (typeof doc.name !== 'string' || doc.name === '') fail(file, 'name', 'expected a name');
  if (graph !== undefined && doc.motion_graph !== undefined && doc.motion_graph !== graph) {
    fail(file, 'motion_graph', `expected ${JSON.stringify(graph)}, the graph the index gives this file`);
  }
  const metric = doc.metric ?? DEFAULT_METRIC;
  if (typeof metric !== 'string') fail(file, 'metric', 'expected a field name');
  if (!Array.isArray(doc.rows) || doc.rows.length === 0) fail(file, 'rows', 'expected at least one row');
  let x = doc.x;
  if (x === undefined) {
    const first = doc.rows[0];
    x = isObject(first) ? Object.keys(first).find((k) => k !== metric && typeof first[k] === 'number') : undefined;
    if (x === undefined) fail(file, 'rows/0', 'no numeric swept parameter (or give "x")');
  }
  if (typeof x !== 'string') fail(file, 'x', 'expected a field name');
  const seriesField = doc.series;
  if (seriesField !== undefined && typeof seriesField !== 'string') fail(file, 'series', 'expected a field name');
  const group = (rows, listName) => {
    const groups = new Map();
    rows.forEach((row, i) => {
      const where = `${listName}/${i}`;
      if (!isObject(row)) fail(file, where, 'expected an object');
      if (typeof row[x] !== 'number' || !Number.isFinite(row[x])) fail(file, `${where}/${x}`, 'expected a number');
      if (!(metric in row)) fail(file, `${where}/${metric}`, 'missing');
      const label = seriesField !== undefined ? String(row[seriesField] ?? '') : '';
      if (!groups.has(label)) groups.set(label, []);
      groups.get(label).push({ x: row[x], ...readValue(row[metric], file, `${where}/${metric}`) });
    });
    return [...groups].map(([label, points]) => ({ label, points: points.sort((a, b) => a.x - b.x) }));
  };
  const thesis = doc.thesis === undefined ? [] : doc.thesis;
  if (!Array.isArray(thesis)) fail(file, 'thesis', 'expected a list of rows');
  const percent = doc.percent ?? metric === 'hit_rate';
  return {
    name: doc.name,
    title: typeof doc.title === 'string' ? doc.title : doc.name,
    note: typeof doc.note === 'string' ? doc.note : '',
    x,
    x_label: typeof doc.x_label === 'string' ? doc.x_label : x,
    metric,
    percent,
    series: group(doc.rows, 'rows'),
    thesis: group(thesis, 'thesis'),
  };
}

/**
 * The y values the charts of `results` draw (means, 95% bounds and the thesis' numbers, in
 * percent where a result says so), with 0: [lo, hi], so charts side by side can share a range.
 */
export function valueRange(results) {
  let lo = 0;
  let hi = 0;
  for (const r of results) {
    const scale = r.percent ? 100 : 1;
    for (const s of [...r.series, ...r.thesis]) {
      for (const p of s.points) {
        lo = Math.min(lo, p.lo * scale, p.mean * scale);
        hi = Math.max(hi, p.hi * scale, p.mean * scale);
      }
    }
  }
  return [lo, hi];
}
