// The lab page: one chart per experiment of the lab's results (index.json lists them), the
// measured mean with its 95% interval as a band, the thesis' numbers dashed beside it.
// ?results=PREFIX reads the files from another folder of the site (the tests' fixtures).

import { ResultError, readIndex, readResult } from './labResults.js';

const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf'];
const params = new URLSearchParams(location.search);
const prefix = params.get('results') ?? 'lab/results/';
const status = document.getElementById('status');
const charts = document.getElementById('charts');
/** For the tests: names drawn and errors met. */
const lab = { drawn: [], errors: [], done: false };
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

function draw(result) {
  const card = document.createElement('section');
  card.className = 'experiment';
  card.dataset.name = result.name;
  const h = document.createElement('h2');
  h.textContent = result.title;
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
  charts.appendChild(card);
  new window.Chart(canvas, {
    type: 'line',
    data: { datasets: datasets(result) },
    options: {
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      parsing: true,
      scales: {
        x: { type: 'linear', title: { display: true, text: result.x_label } },
        y: { beginAtZero: true, title: { display: true, text: result.percent ? `${result.metric} (%)` : result.metric } },
      },
      plugins: {
        legend: { labels: { filter: (item, data) => !data.datasets[item.datasetIndex].ci || item.text.endsWith('CI'), boxWidth: 12, font: { size: 10 } } },
        tooltip: { callbacks: { afterLabel: (c) => (c.raw.n !== undefined ? `n = ${c.raw.n}` : '') } },
      },
    },
  });
  lab.drawn.push(result.name);
}

function drawError(name, message) {
  const card = document.createElement('section');
  card.className = 'experiment';
  const h = document.createElement('h2');
  h.textContent = name;
  const p = document.createElement('p');
  p.className = 'error';
  p.textContent = message;
  card.append(h, p);
  charts.appendChild(card);
  lab.errors.push(message);
}

async function main() {
  if (!window.Chart) throw new ResultError('the chart library did not load');
  const names = readIndex(await fetchJson(`${prefix}index.json`), `${prefix}index.json`);
  status.textContent = `${names.length} experiment(s) from ${prefix}`;
  for (const name of names) {
    const file = `${prefix}${name}.json`;
    try {
      draw(readResult(await fetchJson(file), file));
    } catch (e) {
      drawError(name, e.message);
    }
  }
}

main().catch((e) => {
  status.textContent = `no lab results: ${e.message}`;
  status.className = 'error';
  lab.errors.push(e.message);
}).finally(() => {
  lab.done = true;
});
