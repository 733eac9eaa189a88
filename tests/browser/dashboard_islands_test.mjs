// The dashboard of a running run of islands, in Debian's Chromium: one curve per island, the
// migrations marked, the islands' chart drawn; a generation's best (the best island's) opens in
// the replay; no request to any other host, no console errors.
// node dashboard_islands_test.mjs URL ISLANDS [SCREENSHOT_DIR]
import { launch, guardedPage, canvasStats, check } from './browser.mjs';

const [url, count, screenshots] = process.argv.slice(2);
const origin = new URL(url).origin;
const browser = await launch();
try {
  const { page, foreign, errors } = await guardedPage(browser, [origin], { width: 1400, height: 1100 });
  await page.goto(url);
  // Until a migration is among the rows the islands' chart has drawn (the page redraws after it
  // has taken in a refresh's rows), then one more frame.
  await page.waitForFunction(() => {
    const d = window.bipedevoDashboard;
    const chart = d?.islandChart();
    return chart && chart.data[0].length === d.history.generation.length && d.history.migration.some((m) => m);
  }, null, { timeout: 90000 });
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  const islands = await page.evaluate(() => {
    const { history, islandChart } = window.bipedevoDashboard;
    return { series: islandChart().series.length - 1, rows: history.island_best.length,
      widths: history.island_best.map((row) => row.length), migrations: history.generation.filter((_, i) => history.migration[i]),
      title: document.querySelector('.islands .u-title')?.textContent ?? '' };
  });
  check(islands.series === Number(count), `one curve per island (${islands.series} of ${count})`);
  check(islands.widths.every((w) => w === Number(count)), `every generation has each island's best (${islands.rows} rows)`);
  check(islands.migrations.length > 0 && islands.migrations.every((g) => g % 3 === 0),
    `migrations marked at generations ${islands.migrations.join(', ')} (every 3)`);
  check(islands.title.includes(`${count} islands`), `the islands' chart says what it shows (${islands.title})`);
  const drawn = await canvasStats(page, '.islands canvas');
  check(drawn.differing > 1000, `the islands' curves are drawn (${drawn.differing} pixels)`);
  check(await page.$eval('.diversity', (el) => el.hidden), 'the diversity chart (not computed for islands) is hidden');
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-islands.png`, fullPage: true });

  const generation = await page.evaluate(() => window.bipedevoDashboard.history.generation.at(-1));
  await page.goto(`${origin}/replay?generation=${generation}`);
  await page.waitForSelector('.caption', { timeout: 30000 });
  check((await page.textContent('.caption')).includes(`generation ${generation} `), `generation ${generation}'s best opens in the replay`);

  check(foreign.length === 0, `no request to any other host (${foreign.join(', ') || 'none'})`);
  const real = errors.filter((e) => !e.includes('404'));
  check(real.length === 0, `no console errors (${real.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
