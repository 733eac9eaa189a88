// bipedevo-dashboard --runs DIR in Debian's Chromium: every run folder under DIR listed (a finished
// GA run, a finished MAP-Elites run, a GA run still going), one drawn from its files, a live one's
// curves growing, two compared on one chart, a GA run's best and a map's elite replayed in 3D; no
// request to any other host, no console errors.
// node dashboard_runs_test.mjs URL GA_RUN MAP_RUN LIVE_RUN [SCREENSHOT_DIR]
import { launch, guardedPage, canvasStats, check } from './browser.mjs';

const [url, gaRun, mapRun, liveRun, screenshots] = process.argv.slice(2);
const origin = new URL(url).origin;
const browser = await launch();
try {
  const { page, foreign, errors } = await guardedPage(browser, [origin], { width: 1400, height: 1500 });
  await page.goto(`${url}runs`);
  await page.waitForFunction((n) => window.bipedevoRuns?.runs.length >= n, 3, { timeout: 30000 });
  const listed = await page.evaluate(() => window.bipedevoRuns.runs.map((r) => `${r.path}:${r.kind}:${r.finished}`));
  for (const [path, kind, finished] of [[gaRun, 'ga', true], [mapRun, 'map-elites', true], [liveRun, 'ga', false]]) {
    check(listed.includes(`${path}:${kind}:${finished}`), `the list has ${path} (${kind}, ${finished ? 'finished' : 'going'}): ${listed.join(', ')}`);
  }
  const rowsShown = await page.$$eval('.run-list tbody tr', (rows) => rows.length);
  check(rowsShown === listed.length, `one table row per run (${rowsShown})`);

  // A click on the GA run: its fitness and stop reasons drawn from its stats.csv.
  await page.click(`.run-list a[href="/runs?run=${encodeURIComponent(gaRun)}"]`);
  await page.waitForFunction((p) => window.bipedevoRuns?.view?.path === p, gaRun, { timeout: 30000 });
  const fitness = await canvasStats(page, '.run-fitness canvas');
  check(fitness.differing > 500, `the GA run's fitness is drawn (${fitness.differing} pixels)`);
  const stops = await canvasStats(page, '.run-stops canvas');
  check(stops.differing > 500, `its stop reasons are drawn (${stops.differing} pixels)`);
  const gaAxis = await page.$eval('.run-fitness', (el) => el.textContent);
  check(gaAxis.includes('generation'), 'its x axis counts generations');
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-runs.png`, fullPage: true });

  // Two runs ticked: one chart of both bests over evaluations.
  for (const path of [gaRun, liveRun]) await page.check(`.run-list tr[data-run="${path}"] input`);
  await page.waitForFunction(() => window.bipedevoRuns.comparedViews?.length === 2, null, { timeout: 30000 });
  const compared = await canvasStats(page, '.compare-chart canvas');
  check(compared.differing > 500, `two runs compared on one chart (${compared.differing} pixels)`);
  const legend = await page.$eval('.compare-chart', (el) => el.textContent);
  check(legend.includes(gaRun) && legend.includes(liveRun), 'the comparison names both runs');

  // The live run's curves grow as its master writes generations.
  await page.goto(`${url}runs?run=${encodeURIComponent(liveRun)}`);
  await page.waitForFunction((p) => window.bipedevoRuns?.view?.path === p, liveRun, { timeout: 30000 });
  const before = await page.evaluate(() => window.bipedevoRuns.drawnRows);
  await page.waitForFunction((n) => window.bipedevoRuns.drawnRows > n, before, { timeout: 60000 });
  const after = await page.evaluate(() => window.bipedevoRuns.drawnRows);
  check(after > before, `a live run's curves grow from its files (${before} -> ${after} generations)`);

  // The map: its heat map, coverage and QD-score from its files, the x axis in batches.
  await page.goto(`${url}runs?run=${encodeURIComponent(mapRun)}`);
  await page.waitForFunction((p) => window.bipedevoRuns?.view?.path === p && window.bipedevoRuns.grid, mapRun, { timeout: 30000 });
  const heat = await canvasStats(page, '.map canvas');
  check(heat.differing > 500, `the map's archive is drawn (${heat.differing} pixels)`);
  const qd = await canvasStats(page, '.qd canvas');
  check(qd.differing > 500, `its coverage and QD-score are drawn (${qd.differing} pixels)`);
  const mapAxis = await page.$eval('.run-fitness', (el) => el.textContent);
  check(mapAxis.includes('batch') && !mapAxis.includes('generation'), 'a map\'s fitness chart counts batches');
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-runs-map.png`, fullPage: true });
  // A click on its fittest cell replays that elite.
  const target = await page.evaluate(() => {
    const s = window.bipedevoRuns;
    const best = s.view.archive.elites.reduce((a, b) => (b.fitness > a.fitness ? b : a));
    const [x, y = 0] = best.coordinates;
    const box = s.cellBox(x, y);
    const canvas = document.querySelector('.map canvas');
    const rect = canvas.getBoundingClientRect();
    const scale = rect.width / canvas.width;
    return { cell: best.cell, x: rect.left + (box.left + box.width / 2) * scale, y: rect.top + (box.top + box.height / 2) * scale };
  });
  await Promise.all([page.waitForURL(`**/replay?run=*&cell=${target.cell}`, { timeout: 30000 }), page.mouse.click(target.x, target.y)]);
  await page.waitForSelector('.caption', { timeout: 30000 });
  const cellCaption = await page.textContent('.caption');
  check(cellCaption.includes(`cell ${target.cell}`), `a click on cell ${target.cell} replays its elite (${cellCaption})`);

  // The GA run's best, from the link on its page.
  await page.goto(`${url}runs?run=${encodeURIComponent(gaRun)}`);
  await page.waitForSelector('.replay-best', { timeout: 30000 });
  await Promise.all([page.waitForURL('**/replay?run=*&best=1', { timeout: 30000 }), page.click('.replay-best')]);
  await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
  await page.waitForTimeout(400);
  const frame = await canvasStats(page, '.stage canvas');
  check(frame.differing > frame.width * frame.height * 0.05, `the best's replay draws the biped (${frame.differing} pixels)`);
  const bestCaption = await page.textContent('.caption');
  check(bestCaption.includes('fitness'), `the best's replay says its fitness (${bestCaption.slice(0, 90)})`);
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-runs-replay.png` });

  check(foreign.length === 0, `no request to any other host (${foreign.join(', ') || 'none'})`);
  const real = errors.filter((e) => !e.includes('404'));
  check(real.length === 0, `no console errors (${real.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
