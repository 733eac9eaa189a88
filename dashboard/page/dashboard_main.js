// The dashboard page (served by bipedevo-dashboard): /replay?generation=N shows a generation's
// best in the 3D replay; anything else is the live view of the run.
import uPlot from 'uplot';
import { createReplay } from '../../viewer/src/viewer.js';
import { parsePayload } from '../../viewer/src/payload.js';
import { injectStyles } from '../../viewer/src/styles.js';

injectStyles();
const app = document.getElementById('app');

async function showReplay(generation) {
  document.title = `bipedevo replay: generation ${generation}`;
  const response = await fetch(`/api/replay?generation=${encodeURIComponent(generation)}`);
  if (!response.ok) {
    const body = await response.json().catch(() => ({ error: response.statusText }));
    app.innerHTML = '<p class="problem"></p><p><a href="/">back to the dashboard</a></p>';
    app.querySelector('.problem').textContent = `cannot replay generation ${generation}: ${body.error}`;
    return;
  }
  const replay = parsePayload(await response.arrayBuffer());
  window.bipedevoReplay = createReplay(app, replay);
  const back = document.createElement('a');
  back.href = '/';
  back.className = 'back';
  back.textContent = '← dashboard';
  app.querySelector('.stage').appendChild(back);
}

const MAX_ISLAND_CURVES = 64;  // beyond it a chart is a blur, and its legend a page
const STOP_COLOURS = { completed: '#2a7f3f', fell: '#c0504d', twisted: '#e0a030', running: '#4f81bd', unstable: '#777777', hopeless: '#9467bd' };

function makeChart(element, title, series, options = {}) {
  return new uPlot({
    title, width: element.clientWidth || 560, height: 220,
    scales: { x: { time: false }, ...(options.scales ?? {}) },
    axes: [{ label: 'generation' }, { label: options.yLabel ?? '' }, ...(options.extraAxes ?? [])],
    cursor: { drag: { x: true, y: false } },
    series: [{ label: 'generation' }, ...series],
    hooks: options.hooks ?? {},
  }, [[], ...series.map(() => [])], element);
}

function showDashboard() {
  app.innerHTML = `
    <div class="dashboard">
      <header><h1>bipedevo</h1><span class="run"></span><span class="state"></span>
        <span class="reachability"></span></header>
      <section class="figures"></section>
      <section class="charts">
        <div class="chart fitness"></div><div class="chart islands" hidden></div><div class="chart stops"></div>
        <div class="chart diversity"></div>
      </section>
      <section class="tables">
        <div><h2>Workers</h2><table class="workers"><thead><tr><th>id</th><th>host</th><th>threads</th>
          <th>evaluations</th><th>evals/s</th><th>in flight</th><th>last heard</th></tr></thead><tbody></tbody></table></div>
        <div><h2>Latest generations</h2><p class="hint">click a point of the fitness chart, or a row, to replay that generation's best</p>
          <table class="generations"><thead><tr><th>generation</th><th>best</th><th>mean</th><th>distinct</th><th></th></tr></thead>
          <tbody></tbody></table></div>
      </section>
    </div>`;
  const history = { generation: [], best: [], mean: [], median: [], stops: {}, diversity: [], distinct: [], island_best: [], migration: [] };
  let stopNames = [];
  let drawn = -1;
  const openGeneration = (g) => { location.href = `/replay?generation=${g}`; };
  const fitness = makeChart(app.querySelector('.fitness'), 'fitness (ul)', [
    { label: 'best', stroke: '#2a7f3f', width: 2 }, { label: 'mean', stroke: '#4f81bd' }, { label: 'median', stroke: '#8064a2', dash: [5, 3] },
  ], {
    hooks: { ready: [(u) => u.over.addEventListener('click', () => { if (u.cursor.idx != null) openGeneration(history.generation[u.cursor.idx]); })] },
  });
  let stops = null;
  let islands = null;  // a run of islands: one curve per island, a dashed line at each migration
  let shownIslands = 0;
  const migrationLines = (u) => {
    const { ctx, bbox } = u;
    ctx.save();
    ctx.strokeStyle = '#999';
    ctx.setLineDash([4, 4]);
    history.migration.forEach((migrated, i) => {
      if (!migrated) return;
      const x = Math.round(u.valToPos(history.generation[i], 'x', true));
      ctx.beginPath(); ctx.moveTo(x, bbox.top); ctx.lineTo(x, bbox.top + bbox.height); ctx.stroke();
    });
    ctx.restore();
  };
  const diversity = makeChart(app.querySelector('.diversity'), 'population diversity', [
    { label: 'mean pairwise RMS gene distance', stroke: '#c0504d', scale: 'y' },
    { label: 'distinct genomes', stroke: '#4f81bd', scale: 'n' },
  ], { scales: { n: { range: (u, lo, hi) => [0, Math.max(1, hi)] } }, extraAxes: [{ scale: 'n', side: 1, grid: { show: false } }] });

  function redraw() {
    const x = history.generation;
    fitness.setData([x, history.best, history.mean, history.median]);
    if (stops === null && stopNames.length) {
      stops = makeChart(app.querySelector('.stops'), 'stop reasons (share of the population)',
        stopNames.map((n) => ({ label: n, stroke: STOP_COLOURS[n] ?? '#333', width: 1.5 })), { scales: { y: { range: [0, 1] } } });
    }
    if (stops) {
      const totals = x.map((_, i) => stopNames.reduce((sum, n) => sum + history.stops[n][i], 0) || 1);
      stops.setData([x, ...stopNames.map((n) => history.stops[n].map((v, i) => v / totals[i]))]);
    }
    const count = history.island_best.reduce((n, row) => Math.max(n, row.length), 0);
    if (islands === null && count > 0) {
      const element = app.querySelector('.islands');
      element.hidden = false;
      app.querySelector('.diversity').hidden = true;  // not computed for a run of islands
      shownIslands = Math.min(count, MAX_ISLAND_CURVES);
      islands = makeChart(element, count > shownIslands ? `the first ${shownIslands} of ${count} islands' bests (dashed: migrations)`
        : `${count} islands' bests (dashed: migrations)`,
        Array.from({ length: shownIslands }, (_, k) => ({ label: `island ${k}`, stroke: `hsl(${(k * 137) % 360} 60% 42%)`, width: 1.2 })),
        { hooks: { draw: [migrationLines] } });
    }
    if (islands) islands.setData([x, ...Array.from({ length: shownIslands }, (_, k) => history.island_best.map((row) => row[k] ?? null))]);
    diversity.setData([x, history.diversity, history.distinct]);
    const rows = [];
    for (let i = x.length - 1; i >= 0 && i >= x.length - 8; --i) {
      rows.push(`<tr data-generation="${x[i]}"><td>${x[i]}</td><td>${fmt(history.best[i], 3)}</td><td>${fmt(history.mean[i], 3)}</td>` +
        `<td>${history.distinct[i] ?? '–'}</td><td><a href="/replay?generation=${x[i]}">replay</a></td></tr>`);
    }
    app.querySelector('.generations tbody').innerHTML = rows.join('');
  }

  const fmt = (v, digits = 1) => (v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toFixed(digits));
  const duration = (s) => (s === null || s === undefined ? 'unknown' : s < 90 ? `${s.toFixed(0)} s` : s < 5400 ? `${(s / 60).toFixed(1)} min` : `${(s / 3600).toFixed(1)} h`);

  function showStatus(status) {
    const reach = app.querySelector('.reachability');
    reach.textContent = status.reachable ? 'live' : `master unreachable (${status.error || 'no answer'})`;
    reach.className = `reachability ${status.reachable ? 'live' : 'unreachable'}`;
    const p = status.progress;
    if (!p) return;
    app.querySelector('.run').textContent = `${p.run_id} (${p.controller})`;
    app.querySelector('.state').textContent = p.state;
    app.querySelector('.figures').innerHTML = [
      ['generation', `${p.generation} / ${p.generations}`], ['best', fmt(p.best_fitness, 3)], ['mean', fmt(p.mean_fitness, 3)],
      ['median', fmt(p.median_fitness, 3)], ['evaluations', p.evaluations_done], ['evals/s', fmt(p.evaluations_per_second)],
      ['in flight', p.evaluations_in_flight], ['queued', p.evaluations_queued], ['workers', p.workers_connected],
      ['elapsed', duration(p.elapsed_seconds)], ['ETA', duration(p.remaining_seconds)],
    ].map(([k, v]) => `<div class="figure"><span class="label">${k}</span><span class="value" data-figure="${k}">${v}</span></div>`).join('');
    app.querySelector('.workers tbody').innerHTML = (status.workers ?? []).map((w) =>
      `<tr><td>${escape(w.id)}</td><td>${escape(w.host)}</td><td>${w.threads}</td><td>${w.evaluations_done}</td>` +
      `<td>${fmt(w.evaluations_per_second)}</td><td>${w.in_flight}</td><td>${fmt(w.seconds_since_heard, 1)} s ago</td></tr>`).join('') ||
      '<tr><td colspan="7">no workers (in-process threads, or none connected)</td></tr>';
  }

  async function refresh() {
    try {
      const status = await (await fetch('/api/status')).json();
      showStatus(status);
      // Only what is new: the rows after those the page has.
      while (status.history_length > history.generation.length) {
        const part = await (await fetch(`/api/history?from=${history.generation.length}`)).json();
        if (part.generation.length === 0) break;
        if (!stopNames.length) { stopNames = Object.keys(part.stops); stopNames.forEach((n) => { history.stops[n] = []; }); }
        history.generation.push(...part.generation);
        for (const key of ['best', 'mean', 'median', 'diversity', 'distinct']) history[key].push(...part[key]);
        history.island_best.push(...(part.island_best ?? part.generation.map(() => [])));
        history.migration.push(...(part.migration ?? part.generation.map(() => false)));
        stopNames.forEach((n) => history.stops[n].push(...(part.stops[n] ?? part.generation.map(() => 0))));
      }
      if (status.history_length < history.generation.length) {  // another run: start again
        for (const key of Object.keys(history)) history[key] = key === 'stops' ? {} : [];
        stopNames = [];
      }
      // Redraw only when there is something new: a long run costs the page nothing between generations.
      if (history.generation.length !== drawn) { drawn = history.generation.length; redraw(); }
    } catch (error) {
      const reach = app.querySelector('.reachability');
      reach.textContent = `dashboard unreachable (${error.message})`;
      reach.className = 'reachability unreachable';
    }
  }
  app.querySelector('.generations').addEventListener('click', (event) => {
    const row = event.target.closest('tr[data-generation]');
    if (row && event.target.tagName !== 'A') openGeneration(row.dataset.generation);
  });
  window.bipedevoDashboard = { history, refresh, islandChart: () => islands };
  refresh();
  setInterval(refresh, 1000);
}

function escape(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

const params = new URLSearchParams(location.search);
if (location.pathname === '/replay') showReplay(params.get('generation') ?? ''); else showDashboard();
