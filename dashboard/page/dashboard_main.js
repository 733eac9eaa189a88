// The dashboard page (served by bipedevo-dashboard): /replay?generation=N shows a generation's
// best in the 3D replay (/replay?cell=N a MAP-Elites cell's elite); anything else is the live
// view of the run.
import uPlot from 'uplot';
import { createReplay } from '../../viewer/src/viewer.js';
import { parsePayload } from '../../viewer/src/payload.js';
import { injectStyles } from '../../viewer/src/styles.js';

injectStyles();
const app = document.getElementById('app');

async function showReplay(kind, number) {
  document.title = `bipedevo replay: ${kind} ${number}`;
  const response = await fetch(`/api/replay?${kind}=${encodeURIComponent(number)}`);
  if (!response.ok) {
    const body = await response.json().catch(() => ({ error: response.statusText }));
    app.innerHTML = '<p class="problem"></p><p><a href="/">back to the dashboard</a></p>';
    app.querySelector('.problem').textContent = `cannot replay ${kind} ${number}: ${body.error}`;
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
  const x = options.xLabel ?? 'generation';
  return new uPlot({
    title, width: element.clientWidth || 560, height: 220,
    scales: { x: { time: false }, ...(options.scales ?? {}) },
    axes: [{ label: x }, { label: options.yLabel ?? '' }, ...(options.extraAxes ?? [])],
    cursor: { drag: { x: true, y: false } },
    series: [{ label: x }, ...series],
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
        <div class="chart map" hidden><div class="map-title"></div><canvas width="560" height="400" style="max-width: 100%; height: auto"></canvas>
          <p class="hint">fitness per cell (brighter: farther); click a cell to replay its elite</p></div>
        <div class="chart qd" hidden></div>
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
  const openGeneration = (g) => { if (!mapShown()) location.href = `/replay?generation=${g}`; };  // MAP-Elites keeps cells, not generations
  const mapShown = () => !app.querySelector('.map').hidden;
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
    // A MAP-Elites run counts batches and keeps an archive, not a population: no mean or median.
    const archive = mapShown() ? map.archive : null;
    const population = archive ? [['elites', archive.elites.length],
      ['coverage', `${(100 * archive.elites.length / archive.shape.cells ** archive.shape.descriptors.length).toFixed(1)}%`]]
      : [['mean', fmt(p.mean_fitness, 3)], ['median', fmt(p.median_fitness, 3)]];
    app.querySelector('.figures').innerHTML = [
      [archive ? 'batch' : 'generation', `${p.generation} / ${p.generations}`], ['best', fmt(p.best_fitness, 3)], ...population,
      ['evaluations', p.evaluations_done], ['evals/s', fmt(p.evaluations_per_second)],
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
  const map = { wanted: true, archive: null, drawnAt: -1, grid: null, qd: null };
  async function loadArchive() {
    const response = await fetch('/api/archive');
    if (!response.ok) {
      const body = await response.json().catch(() => ({}));
      if (!body.map_elites) map.wanted = false;  // not a MAP-Elites run (or no --run): stop asking
      return;
    }
    map.archive = await response.json();
    drawArchive();
  }
  // The archive as a heat map over its first two descriptors (over a third: the fittest).
  function drawArchive() {
    const a = map.archive;
    const d = a.shape.descriptors;
    const cells = a.shape.cells;
    const rows = d.length >= 2 ? cells : 1;
    const grid = Array.from({ length: rows }, () => Array(cells).fill(null));
    for (const e of a.elites) {
      const [x, y = 0] = e.coordinates;
      if (grid[y][x] === null || e.fitness > grid[y][x].fitness) grid[y][x] = e;
    }
    map.grid = grid;
    const element = app.querySelector('.map');
    element.hidden = false;
    app.querySelector('.diversity').hidden = true;  // MAP-Elites has no population
    app.querySelector('.generations').parentElement.hidden = true;  // nor generations' bests: its cells are replayed
    const fits = a.elites.map((e) => e.fitness);
    const lo = Math.min(0, ...fits);
    const hi = Math.max(lo + 1e-9, ...fits);
    const canvas = element.querySelector('canvas');
    const ctx = canvas.getContext('2d');
    const pad = { left: 64, bottom: 48, top: 10, right: 72 };
    const w = (canvas.width - pad.left - pad.right) / cells;
    const h = (canvas.height - pad.top - pad.bottom) / rows;
    map.cellBox = (x, y) => ({ left: pad.left + x * w, top: pad.top + (rows - 1 - y) * h, width: w, height: h });
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = '#eee';
    ctx.fillRect(pad.left, pad.top, cells * w, rows * h);
    grid.forEach((row, y) => row.forEach((e, x) => {
      if (!e) return;
      const t = (e.fitness - lo) / (hi - lo);
      ctx.fillStyle = `hsl(${260 - 200 * t} 70% ${25 + 45 * t}%)`;
      const b = map.cellBox(x, y);
      ctx.fillRect(b.left, b.top, Math.ceil(b.width), Math.ceil(b.height));
    }));
    // Axes: five ticks along each descriptor's range, its name below (beside) them.
    const tick = (v) => String(Number(Number(v).toPrecision(3)));
    const bottom = pad.top + rows * h;
    ctx.strokeStyle = '#333';
    ctx.fillStyle = '#333';
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'center';
    for (let i = 0; i <= 4; i += 1) {
      const x = pad.left + (i / 4) * cells * w;
      ctx.beginPath(); ctx.moveTo(x, bottom); ctx.lineTo(x, bottom + 5); ctx.stroke();
      ctx.fillText(tick(d[0].min + (i / 4) * (d[0].max - d[0].min)), x, bottom + 17);
    }
    ctx.font = '12px sans-serif';
    ctx.fillText(d[0].name, pad.left + (cells * w) / 2, canvas.height - 8);
    if (d.length >= 2) {
      ctx.textAlign = 'right';
      ctx.font = '11px sans-serif';
      for (let i = 0; i <= 4; i += 1) {
        const y = bottom - (i / 4) * rows * h;
        ctx.beginPath(); ctx.moveTo(pad.left - 5, y); ctx.lineTo(pad.left, y); ctx.stroke();
        ctx.fillText(tick(d[1].min + (i / 4) * (d[1].max - d[1].min)), pad.left - 8, y + 4);
      }
      ctx.save(); ctx.translate(14, pad.top + (rows * h) / 2); ctx.rotate(-Math.PI / 2);
      ctx.textAlign = 'center'; ctx.font = '12px sans-serif';
      ctx.fillText(d[1].name, 0, 0); ctx.restore();
    }
    // The colour scale: fitness from lo (bottom) to hi (top), in the cells' colours.
    const bar = { left: canvas.width - pad.right + 14, width: 14, top: pad.top, height: rows * h };
    for (let i = 0; i < bar.height; i += 1) {
      const t = 1 - i / bar.height;
      ctx.fillStyle = `hsl(${260 - 200 * t} 70% ${25 + 45 * t}%)`;
      ctx.fillRect(bar.left, bar.top + i, bar.width, 1);
    }
    ctx.strokeRect(bar.left, bar.top, bar.width, bar.height);
    ctx.fillStyle = '#333';
    ctx.textAlign = 'left';
    ctx.font = '11px sans-serif';
    ctx.fillText(tick(hi), bar.left + bar.width + 3, bar.top + 9);
    ctx.fillText(tick((lo + hi) / 2), bar.left + bar.width + 3, bar.top + bar.height / 2 + 4);
    ctx.fillText(tick(lo), bar.left + bar.width + 3, bar.top + bar.height);
    ctx.save(); ctx.translate(canvas.width - 4, pad.top + bar.height / 2); ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center'; ctx.fillText('fitness (ul)', 0, 0); ctx.restore();
    ctx.textAlign = 'start';
    const size = cells ** d.length;
    element.querySelector('.map-title').textContent = `archive after batch ${a.batch}: ${a.elites.length} of ${size} cells ` +
      `(${(100 * a.elites.length / size).toFixed(1)}%), fitness ${lo.toFixed(2)} .. ${hi.toFixed(2)} ul` +
      (d.length > 2 ? ` (the fittest over ${d[2].name})` : '');
    if (map.qd === null) {
      const qdElement = app.querySelector('.qd');
      qdElement.hidden = false;
      map.qd = makeChart(qdElement, 'coverage and QD-score', [
        { label: 'coverage', stroke: '#2a7f3f', scale: 'c' }, { label: 'QD-score', stroke: '#4f81bd', scale: 'y' },
      ], { xLabel: 'evaluations', scales: { c: { range: [0, 1] } }, extraAxes: [{ scale: 'c', side: 1, grid: { show: false } }] });
    }
    map.qd.setData([a.qd.evaluations, a.qd.coverage, a.qd.qd_score]);
  }
  app.querySelector('.map canvas').addEventListener('click', (event) => {
    if (!map.grid) return;
    const canvas = event.currentTarget;
    const px = (event.offsetX * canvas.width) / canvas.clientWidth;
    const py = (event.offsetY * canvas.height) / canvas.clientHeight;
    map.grid.forEach((row, y) => row.forEach((e, x) => {
      const b = map.cellBox(x, y);
      if (e && px >= b.left && px < b.left + b.width && py >= b.top && py < b.top + b.height) location.href = `/replay?cell=${e.cell}`;
    }));
  });
  // One refresh at a time: two overlapping ones (a slow answer, a busy machine) would both append
  // the same new rows, and the page would take the doubled history for another run's.
  let refreshing = false;
  const refreshAll = async () => {
    if (refreshing) return;
    refreshing = true;
    try {
      await refresh();
      if (map.wanted && drawn !== map.drawnAt) { map.drawnAt = drawn; await loadArchive().catch(() => {}); }
    } finally {
      refreshing = false;
    }
  };
  window.bipedevoDashboard = { history, refresh: refreshAll, islandChart: () => islands, map };
  refreshAll();
  setInterval(refreshAll, 1000);
}

function escape(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

const params = new URLSearchParams(location.search);
if (location.pathname === '/replay') {
  if (params.has('cell')) showReplay('cell', params.get('cell')); else showReplay('generation', params.get('generation') ?? '');
} else {
  showDashboard();
}
