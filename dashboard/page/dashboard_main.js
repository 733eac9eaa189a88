// The dashboard page (served by bipedevo-dashboard): /replay?generation=N shows a generation's
// best in the 3D replay (/replay?cell=N a MAP-Elites cell's elite; with &run=PATH, of a run under
// --runs, and &best=1 its best.json); /runs (and / without a master) browses the runs under --runs;
// anything else is the live view of the run.
import uPlot from 'uplot';
import { createReplay } from '../../viewer/src/viewer.js';
import { parsePayload } from '../../viewer/src/payload.js';
import { injectStyles } from '../../viewer/src/styles.js';

injectStyles();
const app = document.getElementById('app');

// KIND: generation, cell or best; RUN: a run's path under --runs, or null (the live run's).
async function showReplay(kind, number, run) {
  const what = kind === 'best' ? 'the best' : `${kind} ${number}`;
  document.title = `bipedevo replay: ${run ? `${run}, ` : ''}${what}`;
  const query = `${kind}=${encodeURIComponent(number)}`;
  const response = await fetch(run ? `/api/run/replay?path=${encodeURIComponent(run)}&${query}` : `/api/replay?${query}`);
  const backHref = run ? `/runs?run=${encodeURIComponent(run)}` : '/';
  if (!response.ok) {
    const body = await response.json().catch(() => ({ error: response.statusText }));
    app.innerHTML = `<p class="problem"></p><p><a href="${backHref}">back</a></p>`;
    app.querySelector('.problem').textContent = `cannot replay ${what}: ${body.error}`;
    return;
  }
  const replay = parsePayload(await response.arrayBuffer());
  window.bipedevoReplay = createReplay(app, replay);
  const back = document.createElement('a');
  back.href = backHref;
  back.className = 'back';
  back.textContent = run ? '← runs' : '← dashboard';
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

// A MAP-Elites archive drawn on CANVAS as a heat map over its first two descriptors (over a third:
// the fittest), with ticks along each descriptor and a colour scale of fitness. Returns the grid of
// elites drawn, each cell's box on the canvas, and a title saying what it shows.
function paintArchive(canvas, a) {
  const d = a.shape.descriptors;
  const cells = a.shape.cells;
  const rows = d.length >= 2 ? cells : 1;
  const grid = Array.from({ length: rows }, () => Array(cells).fill(null));
  for (const e of a.elites) {
    const [x, y = 0] = e.coordinates;
    if (grid[y][x] === null || e.fitness > grid[y][x].fitness) grid[y][x] = e;
  }
  const fits = a.elites.map((e) => e.fitness);
  const lo = Math.min(0, ...fits);
  const hi = Math.max(lo + 1e-9, ...fits);
  const ctx = canvas.getContext('2d');
  const pad = { left: 64, bottom: 48, top: 10, right: 72 };
  const w = (canvas.width - pad.left - pad.right) / cells;
  const h = (canvas.height - pad.top - pad.bottom) / rows;
  const cellBox = (x, y) => ({ left: pad.left + x * w, top: pad.top + (rows - 1 - y) * h, width: w, height: h });
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#eee';
  ctx.fillRect(pad.left, pad.top, cells * w, rows * h);
  grid.forEach((row, y) => row.forEach((e, x) => {
    if (!e) return;
    const t = (e.fitness - lo) / (hi - lo);
    ctx.fillStyle = `hsl(${260 - 200 * t} 70% ${25 + 45 * t}%)`;
    const b = cellBox(x, y);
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
  const title = `archive after batch ${a.batch}: ${a.elites.length} of ${size} cells ` +
    `(${(100 * a.elites.length / size).toFixed(1)}%), fitness ${lo.toFixed(2)} .. ${hi.toFixed(2)} ul` +
    (d.length > 2 ? ` (the fittest over ${d[2].name})` : '');
  return { grid, cellBox, title };
}

// The elite of the heat map's cell a click on its canvas landed in (paintArchive's grid and boxes), or null.
function eliteAt(event, grid, cellBox) {
  const canvas = event.currentTarget;
  const px = (event.offsetX * canvas.width) / canvas.clientWidth;
  const py = (event.offsetY * canvas.height) / canvas.clientHeight;
  for (let y = 0; y < grid.length; y += 1) {
    for (let x = 0; x < grid[y].length; x += 1) {
      const b = cellBox(x, y);
      if (grid[y][x] && px >= b.left && px < b.left + b.width && py >= b.top && py < b.top + b.height) return grid[y][x];
    }
  }
  return null;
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
  // A MAP-Elites run's rows are batches: its chart is made again with that axis once its archive shows.
  const makeFitness = (xLabel) => makeChart(app.querySelector('.fitness'), 'fitness (ul)', [
    { label: 'best', stroke: '#2a7f3f', width: 2 }, { label: 'mean', stroke: '#4f81bd' }, { label: 'median', stroke: '#8064a2', dash: [5, 3] },
  ], {
    xLabel,
    hooks: { ready: [(u) => u.over.addEventListener('click', () => { if (u.cursor.idx != null) openGeneration(history.generation[u.cursor.idx]); })] },
  });
  let fitness = makeFitness('generation');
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
  // The archive as a heat map (paintArchive), and coverage and QD-score over evaluations.
  function drawArchive() {
    const a = map.archive;
    const element = app.querySelector('.map');
    element.hidden = false;
    app.querySelector('.diversity').hidden = true;  // MAP-Elites has no population
    app.querySelector('.generations').parentElement.hidden = true;  // nor generations' bests: its cells are replayed
    const painted = paintArchive(element.querySelector('canvas'), a);
    map.grid = painted.grid;
    map.cellBox = painted.cellBox;
    element.querySelector('.map-title').textContent = painted.title;
    if (map.qd === null) {
      fitness.destroy();
      fitness = makeFitness('batch');
      fitness.setData([history.generation, history.best, history.mean, history.median]);
      const qdElement = app.querySelector('.qd');
      qdElement.hidden = false;
      map.qd = makeChart(qdElement, 'coverage and QD-score', [
        { label: 'coverage', stroke: '#2a7f3f', scale: 'c' }, { label: 'QD-score', stroke: '#4f81bd', scale: 'y' },
      ], { xLabel: 'evaluations', scales: { c: { range: [0, 1] } }, extraAxes: [{ scale: 'c', side: 1, grid: { show: false } }] });
    }
    map.qd.setData([a.qd.evaluations, a.qd.coverage, a.qd.qd_score]);
  }
  app.querySelector('.map canvas').addEventListener('click', (event) => {
    const elite = map.grid && eliteAt(event, map.grid, map.cellBox);
    if (elite) location.href = `/replay?cell=${elite.cell}`;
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
  window.bipedevoDashboard = { history, refresh: refreshAll, islandChart: () => islands, fitnessChart: () => fitness, map };
  refreshAll();
  setInterval(refreshAll, 1000);
}

// The runs under --runs: a table of them; one chosen (?run=PATH) drawn from its files (fitness,
// stop reasons; a map's archive, coverage and QD-score), its best and kept generations replayed;
// two or more ticked compared on one chart of best fitness over evaluations. Re-read every few
// seconds, so a live run's curves grow.
function showRuns() {
  document.title = 'bipedevo runs';
  app.innerHTML = `
    <div class="dashboard runs">
      <header><h1>bipedevo runs</h1><span class="root"></span><span class="reachability"></span></header>
      <section class="compare" hidden><div class="chart compare-chart"></div></section>
      <section class="selected" hidden><h2 class="run-title"></h2><p class="actions"></p>
        <div class="charts"><div class="chart run-fitness"></div><div class="chart run-stops"></div>
          <div class="chart map" hidden><div class="map-title"></div><canvas width="560" height="400" style="max-width: 100%; height: auto"></canvas>
            <p class="hint">fitness per cell (brighter: farther); click a cell to replay its elite</p></div>
          <div class="chart qd" hidden></div></div>
      </section>
      <section class="tables"><div><h2>Runs</h2><p class="hint">click a run to draw it; tick two or more to compare them</p>
        <table class="run-list"><thead><tr><th>compare</th><th>run</th><th>kind</th><th>controller</th><th>seed</th>
          <th>rows</th><th>best</th><th>state</th></tr></thead><tbody></tbody></table></div></section>
    </div>`;
  const params = new URLSearchParams(location.search);
  const state = { runs: [], selected: params.get('run'), view: null, compared: new Set(), charts: {}, drawnRows: -1, comparedKey: '' };
  window.bipedevoRuns = state;
  const fmt = (v, digits = 3) => (v === null || v === undefined ? '–' : Number(v).toFixed(digits));
  const replayHref = (run, query) => `/replay?run=${encodeURIComponent(run)}&${query}`;
  const chartOf = (name, element, title, series, options) => {
    state.charts[name]?.destroy();
    state.charts[name] = makeChart(element, title, series, options);
    return state.charts[name];
  };
  // Evaluations so far at each row: a GA's stats.csv counts each generation's, qd.csv the total.
  const evaluationsOf = (view) => {
    const e = view.columns.evaluations ?? [];
    if (view.kind === 'map-elites') return e;
    let sum = 0;
    return e.map((v) => (sum += v ?? 0));
  };

  function drawList() {
    app.querySelector('.run-list tbody').innerHTML = state.runs.map((r) =>
      `<tr data-run="${escape(r.path)}" class="${r.path === state.selected ? 'chosen' : ''}">` +
      `<td><input type="checkbox" ${state.compared.has(r.path) ? 'checked' : ''}></td>` +
      `<td><a href="/runs?run=${encodeURIComponent(r.path)}">${escape(r.path)}</a></td><td>${r.kind}</td>` +
      `<td>${escape(r.controller ?? '–')}</td><td>${r.seed ?? '–'}</td><td>${r.rows}</td><td>${fmt(r.best)}</td>` +
      `<td>${r.finished ? 'finished' : 'running or stopped'}</td></tr>`).join('') ||
      '<tr><td colspan="8">no run folders (none holds a stats.csv or a qd.csv)</td></tr>';
  }

  function drawRun(view) {
    const section = app.querySelector('.selected');
    section.hidden = false;
    const columns = view.columns;
    const map = view.kind === 'map-elites';
    const x = map ? columns.batch : columns.generation;
    const rows = (x ?? []).length;
    if (rows === state.drawnRows && view.path === state.view?.path) return;
    state.view = view;
    state.drawnRows = rows;
    section.querySelector('.run-title').textContent = `${view.path}: ${view.kind}, ${rows} ${map ? 'batches' : 'generations'}` +
      (view.finished ? ', finished' : ', running or stopped');
    // Which panels show, first: each chart takes its width from its panel when made.
    const stopNames = Object.keys(STOP_COLOURS).filter((n) => columns[n]);
    const stopsElement = section.querySelector('.run-stops');
    stopsElement.hidden = stopNames.length === 0;
    const mapElement = section.querySelector('.map');
    mapElement.hidden = !(map && view.archive);
    section.querySelector('.qd').hidden = !map;
    const kept = new Set(view.generations);
    section.querySelector('.actions').innerHTML = (view.finished ? `<a class="replay-best" href="${replayHref(view.path, 'best=1')}">replay its best</a>` : '') +
      (kept.size ? ` <span class="hint">click a point of the fitness chart to replay that generation's best</span>` : '');
    const series = [{ label: 'best', stroke: '#2a7f3f', width: 2 }];
    const data = [x, columns.best];
    for (const [name, stroke, dash] of [['mean', '#4f81bd'], ['median', '#8064a2', [5, 3]], ['worst', '#c0504d', [2, 3]]]) {
      if (columns[name]) { series.push({ label: name, stroke, ...(dash ? { dash } : {}) }); data.push(columns[name]); }
    }
    const fitness = chartOf('fitness', section.querySelector('.run-fitness'), 'fitness (ul)', series, {
      xLabel: map ? 'batch' : 'generation',
      hooks: { ready: [(u) => u.over.addEventListener('click', () => {
        const g = u.cursor.idx != null ? x[u.cursor.idx] : null;
        if (g !== null && kept.has(g)) location.href = replayHref(view.path, `generation=${g}`);
      })] },
    });
    fitness.setData(data);
    if (stopNames.length) {
      const totals = x.map((_, i) => stopNames.reduce((sum, n) => sum + (columns[n][i] ?? 0), 0) || 1);
      chartOf('stops', stopsElement, 'stop reasons (share of the population)',
        stopNames.map((n) => ({ label: n, stroke: STOP_COLOURS[n], width: 1.5 })), { scales: { y: { range: [0, 1] } } })
        .setData([x, ...stopNames.map((n) => columns[n].map((v, i) => (v ?? 0) / totals[i]))]);
    }
    if (map) {
      chartOf('qd', section.querySelector('.qd'), 'coverage and QD-score', [
        { label: 'coverage', stroke: '#2a7f3f', scale: 'c' }, { label: 'QD-score', stroke: '#4f81bd', scale: 'y' },
      ], { xLabel: 'evaluations', scales: { c: { range: [0, 1] } }, extraAxes: [{ scale: 'c', side: 1, grid: { show: false } }] })
        .setData([columns.evaluations, columns.coverage, columns.qd_score]);
      if (view.archive) {
        const painted = paintArchive(mapElement.querySelector('canvas'), view.archive);
        state.grid = painted.grid;
        state.cellBox = painted.cellBox;
        mapElement.querySelector('.map-title').textContent = painted.title;
      }
    }
  }

  async function drawCompared() {
    const paths = state.runs.map((r) => r.path).filter((p) => state.compared.has(p));
    const section = app.querySelector('.compare');
    section.hidden = paths.length < 2;
    if (paths.length < 2) return;
    const views = await Promise.all(paths.map(async (p) => (await fetch(`/api/run?path=${encodeURIComponent(p)}`)).json()));
    const key = views.map((v) => `${v.path}:${(v.columns.best ?? []).length}`).join('|');
    if (key === state.comparedKey) return;
    state.comparedKey = key;
    const joined = uPlot.join(views.map((v) => [evaluationsOf(v), v.columns.best]));
    chartOf('compare', section.querySelector('.compare-chart'), `best fitness of ${paths.length} runs (ul)`,
      views.map((v, k) => ({ label: v.path, stroke: `hsl(${(k * 137) % 360} 60% 42%)`, width: 1.5, spanGaps: true })),
      { xLabel: 'evaluations' }).setData(joined);
    state.comparedViews = views;
  }

  async function refresh() {
    const reach = app.querySelector('.reachability');
    try {
      const list = await (await fetch('/api/runs')).json();
      if (list.error) throw new Error(list.error);
      app.querySelector('.root').textContent = `${list.root}: ${list.runs.length} runs`;
      state.runs = list.runs;
      drawList();
      if (state.selected) {
        const response = await fetch(`/api/run?path=${encodeURIComponent(state.selected)}`);
        const view = await response.json();
        if (!response.ok) throw new Error(`${state.selected}: ${view.error}`);
        drawRun(view);
      }
      await drawCompared();
      reach.textContent = '';
      reach.className = 'reachability';
    } catch (error) {
      reach.textContent = error.message;
      reach.className = 'reachability unreachable';
    }
  }
  app.querySelector('.run-list').addEventListener('change', (event) => {
    const row = event.target.closest('tr[data-run]');
    if (!row) return;
    const path = row.dataset.run;
    if (event.target.checked) state.compared.add(path); else state.compared.delete(path);
    drawCompared();
  });
  app.querySelector('.map canvas').addEventListener('click', (event) => {
    const elite = state.grid && eliteAt(event, state.grid, state.cellBox);
    if (elite) location.href = replayHref(state.view.path, `cell=${elite.cell}`);
  });
  let refreshing = false;
  state.refresh = async () => {
    if (refreshing) return;
    refreshing = true;
    try { await refresh(); } finally { refreshing = false; }
  };
  state.refresh();
  setInterval(state.refresh, 5000);
}

function escape(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

const params = new URLSearchParams(location.search);
if (location.pathname === '/replay') {
  const run = params.get('run');
  if (params.has('best')) showReplay('best', '1', run);
  else if (params.has('cell')) showReplay('cell', params.get('cell'), run);
  else showReplay('generation', params.get('generation') ?? '', run);
} else if (app.dataset.mode === 'runs') {
  showRuns();
} else {
  showDashboard();
}
