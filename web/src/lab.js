// The lab page: one chart per experiment of the lab's results (index.json lists them), the
// measured mean with its 95% interval as a band, the thesis' numbers dashed beside it. An
// experiment run on more than one motion graph gets a chart per graph, side by side on one
// y range.
// ?results=PREFIX reads the files from another folder of the site (the tests' fixtures).

import {
  DEFAULT_GRAPH, GRAPHS, ResultError, chartName, readIndex, readResult, resultFile, valueRange,
} from './labResults.js';

const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf'];
const params = new URLSearchParams(location.search);
const prefix = params.get('results') ?? 'lab/results/';
const status = document.getElementById('status');
const charts = document.getElementById('charts');
/**
 * For the tests: the experiments drawn (each once, in the index's order), the charts drawn
 * (NAME, or NAME.GRAPH off the thesis' graph), each chart's y range, the links to recorded
 * runs this server plays (watch) and the errors met.
 */
const lab = { drawn: [], charts: [], yRanges: {}, watch: [], errors: [], done: false };
window.feintLab = lab;

async function fetchJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw new ResultError(`${url}: HTTP ${response.status}`);
  try {
    return await response.json();
  } catch (e) {
    throw new ResultError(`${url}: not valid JSON (${e.message})`);
  }
}

function datasets(result) {
  const scale = result.percent ? 100 : 1;
  const out = [];
  result.series.forEach((s, i) => {
    const colour = COLOURS[i % COLOURS.length];
    const label = s.label ? `measured: ${s.label}` : 'measured';
    const lo = s.points.map((p) => ({ x: p.x, y: p.lo * scale }));
    const hi = s.points.map((p) => ({ x: p.x, y: p.hi * scale }));
    out.push({ label: `${label} 95% lo`, data: lo, borderWidth: 0, pointRadius: 0, fill: false, ci: true });
    out.push({ label: `${label} 95% CI`, data: hi, borderWidth: 0, pointRadius: 0, fill: '-1',
      backgroundColor: `${colour}33`, ci: true });
    out.push({ label, data: s.points.map((p) => ({ x: p.x, y: p.mean * scale, n: p.n })),
      borderColor: colour, backgroundColor: colour, pointRadius: 3, tension: 0 });
  });
  result.thesis.forEach((s, i) => {
    const match = result.series.findIndex((m) => m.label === s.label);
    const colour = COLOURS[(match >= 0 ? match : i) % COLOURS.length];
    out.push({ label: s.label ? `thesis: ${s.label}` : 'thesis', data: s.points.map((p) => ({ x: p.x, y: p.mean * scale })),
      borderColor: colour, borderDash: [6, 4], backgroundColor: '#fff', pointStyle: 'rectRot', pointRadius: 4 });
  });
  return out;
}

/** A chart card: its title, the result's note and a canvas; returns {card, canvas}. */
function chartCard(result, title) {
  const card = document.createElement('div');
  card.className = 'graph';
  const h = document.createElement('h2');
  h.textContent = title;
  card.appendChild(h);
  if (result.note) {
    const p = document.createElement('p');
    p.textContent = result.note;
    card.appendChild(p);
  }
  const box = document.createElement('div');
  box.className = 'chart';
  const canvas = document.createElement('canvas');
  box.appendChild(canvas);
  card.appendChild(box);
  return { card, canvas };
}

/** Draws one result on a canvas already in the page, its y axis spanning at least `range`. */
function drawChart(canvas, result, range) {
  return new window.Chart(canvas, {
    type: 'line',
    data: { datasets: datasets(result) },
    options: {
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      parsing: true,
      scales: {
        x: { type: 'linear', title: { display: true, text: result.x_label } },
        y: { beginAtZero: true, suggestedMin: range[0], suggestedMax: range[1],
          title: { display: true, text: result.percent ? `${result.metric} (%)` : result.metric } },
      },
      plugins: {
        legend: { labels: { filter: (item, data) => !data.datasets[item.datasetIndex].ci || item.text.endsWith('CI'), boxWidth: 12, font: { size: 10 } } },
        tooltip: { callbacks: { afterLabel: (c) => (c.raw.n !== undefined ? `n = ${c.raw.n}` : '') } },
      },
    },
  });
}

/** Gives charts side by side one y range (the widest of theirs) should their ticks differ. */
function alignY(drawnCharts) {
  const lo = Math.min(...drawnCharts.map((c) => c.scales.y.min));
  const hi = Math.max(...drawnCharts.map((c) => c.scales.y.max));
  for (const c of drawnCharts) {
    if (c.scales.y.min === lo && c.scales.y.max === hi) continue;
    c.options.scales.y.min = lo;
    c.options.scales.y.max = hi;
    c.update();
  }
}

/** An error in place of a chart: a title, and the message in red. */
function errorCard(title, message) {
  const card = document.createElement('div');
  card.className = 'graph';
  const h = document.createElement('h2');
  h.textContent = title;
  const p = document.createElement('p');
  p.className = 'error';
  p.textContent = message;
  card.append(h, p);
  lab.errors.push(message);
  return card;
}

/** Reads an experiment's result on each of its graphs: [{graph, result}] or [{graph, error}]. */
async function readGraphs(name, graphs) {
  const out = [];
  for (const graph of graphs) {
    const file = `${prefix}${resultFile(name, graph)}`;
    try {
      out.push({ graph, result: readResult(await fetchJson(file), file, graph) });
    } catch (e) {
      out.push({ graph, error: e.message });
    }
  }
  return out;
}

/**
 * Draws one experiment: its chart as before when the thesis' graph is its only one, else one
 * chart per graph side by side in one row, every chart on the same y range. A graph whose file
 * cannot be drawn shows its error in its place; the others still draw.
 */
/**
 * The runs of an experiment that this server plays live (feint-server --watch of a run that
 * feint-lab run --record wrote: rooms named NAME_pK), as links to a spectator who follows the
 * avatar and its tree; [] when there are none.
 */
function watchLinks(name, rooms) {
  const links = [];
  for (const room of rooms) {
    const m = /^(.*)_p(\d+)$/.exec(room);
    if (!m || m[1] !== name) continue;
    const a = document.createElement('a');
    a.href = `/?room=${encodeURIComponent(room)}&role=spectator&follow=0`;
    a.textContent = `point ${m[2]}`;
    a.className = 'watch';
    links.push(a);
  }
  return links;
}

/** The names of the rooms this server runs ([] when it does not say). */
async function serverRooms() {
  try {
    const list = await fetchJson('/rooms');
    return Array.isArray(list) ? list.map((r) => String(r.name)) : [];
  } catch {
    return [];
  }
}

async function drawExperiment({ name, graphs }, rooms) {
  const read = await readGraphs(name, graphs);
  const single = graphs.length === 1 && graphs[0] === DEFAULT_GRAPH;
  const section = document.createElement('section');
  section.className = graphs.length > 1 ? 'experiment row' : 'experiment';
  section.dataset.name = name;
  charts.appendChild(section);
  const range = valueRange(read.filter((r) => r.result).map((r) => r.result));
  const drawn = [];
  for (const { graph, result, error } of read) {
    const title = (base) => (single ? base : `${base}: ${GRAPHS[graph]}`);
    if (error) {
      section.appendChild(errorCard(title(name), error));
      continue;
    }
    const { card, canvas } = chartCard(result, title(result.title));
    card.dataset.chart = chartName(name, graph);
    section.appendChild(card);
    drawn.push({ id: chartName(name, graph), chart: drawChart(canvas, result, range) });
  }
  const links = watchLinks(name, rooms);
  if (links.length > 0) {
    const p = document.createElement('p');
    p.className = 'watch-runs';
    p.append('Watch a recorded run, tree and all: ');
    links.forEach((a, i) => p.append(...(i > 0 ? [', ', a] : [a])));
    section.appendChild(p);
    lab.watch.push(...links.map((a) => a.getAttribute('href')));
  }
  if (drawn.length === 0) return;
  alignY(drawn.map((d) => d.chart));
  lab.drawn.push(name);
  for (const { id, chart } of drawn) {
    lab.charts.push(id);
    lab.yRanges[id] = [chart.scales.y.min, chart.scales.y.max];
  }
}

async function main() {
  if (!window.Chart) throw new ResultError('the chart library did not load');
  const experiments = readIndex(await fetchJson(`${prefix}index.json`), `${prefix}index.json`);
  status.textContent = `${experiments.length} experiment(s) from ${prefix}`;
  const rooms = await serverRooms();
  for (const experiment of experiments) await drawExperiment(experiment, rooms);
}

main().catch((e) => {
  status.textContent = `no lab results: ${e.message}`;
  status.className = 'error';
  lab.errors.push(e.message);
}).finally(() => {
  lab.done = true;
});
