// The dashboard of a running MAP-Elites run, in Debian's Chromium: the archive drawn as a heat
// map that grows with the batches, coverage and QD-score over evaluations; a click on a cell
// opens that cell's elite in the 3D replay; no request to any other host, no console errors.
// node dashboard_map_test.mjs URL [SCREENSHOT_DIR]
import { launch, guardedPage, canvasStats, check } from './browser.mjs';

const [url, screenshots] = process.argv.slice(2);
const origin = new URL(url).origin;
const browser = await launch();
try {
  const { page, foreign, errors } = await guardedPage(browser, [origin], { width: 1400, height: 1300 });
  await page.goto(url);
  // Until the archive drawn holds a few elites and a second batch's row is in the QD chart.
  await page.waitForFunction(() => {
    const m = window.bipedevoDashboard?.map;
    return m?.archive && m.archive.elites.length >= 5 && m.qd && m.qd.data[0].length >= 2;
  }, null, { timeout: 90000 });
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  const seen = await page.evaluate(() => {
    const { archive } = window.bipedevoDashboard.map;
    return { elites: archive.elites.length, batch: archive.batch, genes: archive.elites.some((e) => 'genes' in e),
      title: document.querySelector('.map-title').textContent, cells: archive.shape.cells };
  });
  check(seen.title.includes(`archive after batch ${seen.batch}: ${seen.elites} of ${seen.cells ** 2} cells`),
    `the map says what it shows (${seen.title})`);
  check(!seen.genes, 'the page is sent the elites without their genes');
  // A MAP-Elites run counts batches and has no population: its figures say so.
  await page.waitForFunction(() => [...document.querySelectorAll('.figures .label')].some((e) => e.textContent === 'batch'),
    null, { timeout: 15000 });
  const labels = await page.$$eval('.figures .label', (els) => els.map((e) => e.textContent));
  check(labels.includes('batch') && labels.includes('elites') && !labels.includes('generation') && !labels.includes('mean') &&
    !labels.includes('median'), `the figures count batches and elites, no mean or median (${labels.join(', ')})`);
  const drawn = await canvasStats(page, '.map canvas');
  check(drawn.differing > 500, `the heat map is drawn (${drawn.differing} pixels)`);
  const qd = await canvasStats(page, '.qd canvas');
  check(qd.differing > 500, `coverage and QD-score are drawn (${qd.differing} pixels)`);
  check(await page.$eval('.diversity', (el) => el.hidden), 'the diversity chart (no population) is hidden');
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-map.png`, fullPage: true });

  // Click the middle of the fittest elite's cell: its replay opens.
  const target = await page.evaluate(() => {
    const m = window.bipedevoDashboard.map;
    const best = m.archive.elites.reduce((a, b) => (b.fitness > a.fitness ? b : a));
    const [x, y = 0] = best.coordinates;
    const box = m.cellBox(x, y);
    const canvas = document.querySelector('.map canvas').getBoundingClientRect();
    const scale = canvas.width / document.querySelector('.map canvas').width;
    return { cell: best.cell, x: canvas.left + (box.left + box.width / 2) * scale, y: canvas.top + (box.top + box.height / 2) * scale };
  });
  await Promise.all([page.waitForURL(`**/replay?cell=${target.cell}`, { timeout: 30000 }), page.mouse.click(target.x, target.y)]);
  await page.waitForSelector('.caption', { timeout: 30000 });
  const caption = await page.textContent('.caption');
  check(caption.includes(`map-elites cell ${target.cell} `), `a click on cell ${target.cell} opens its elite in the replay (${caption})`);

  check(foreign.length === 0, `no request to any other host (${foreign.join(', ') || 'none'})`);
  const real = errors.filter((e) => !e.includes('404'));
  check(real.length === 0, `no console errors (${real.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
