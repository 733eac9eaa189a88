// The dashboard of a running evolution, in Debian's Chromium: the generation advances without a
// reload; a generation's best opens in the replay, whose canvas is drawn and moves; no request
// goes to any other host; no console errors. Then the master is killed (the page says so and
// keeps what it had) and restarted (the page recovers).
// node dashboard_test.mjs URL CONTROL_FIFO_DIR [SCREENSHOT_DIR]
import { existsSync, writeFileSync } from 'node:fs';
import { launch, guardedPage, canvasStats, check } from './browser.mjs';

const [url, control, screenshots] = process.argv.slice(2);
const origin = new URL(url).origin;
const ask = async (what) => {  // the shell script does what the test asks, then touches .done
  writeFileSync(`${control}/${what}`, '');
  for (let i = 0; i < 600 && !existsSync(`${control}/${what}.done`); ++i) await new Promise((r) => setTimeout(r, 100));
  check(existsSync(`${control}/${what}.done`), `the harness did '${what}'`);
};
const figure = (page, name) => page.textContent(`[data-figure="${name}"]`);
const generationOf = async (page) => Number((await figure(page, 'generation')).split('/')[0]);

const browser = await launch();
try {
  const { page, foreign, errors } = await guardedPage(browser, [origin], { width: 1400, height: 900 });
  let navigations = 0;
  page.on('framenavigated', (frame) => { if (frame === page.mainFrame()) navigations++; });
  await page.goto(url);
  await page.waitForSelector('[data-figure="generation"]', { timeout: 20000 });
  const first = await generationOf(page);
  await page.waitForFunction((g) => Number(document.querySelector('[data-figure="generation"]').textContent.split('/')[0]) > g,
    first, { timeout: 60000 });
  const later = await generationOf(page);
  check(later > first && navigations === 1, `the generation advances without a reload (${first} -> ${later})`);
  // The table is drawn once the page has taken in a refresh's rows: wait for the rows themselves.
  await page.waitForFunction(() => document.querySelectorAll('.generations tbody tr').length >= 3, null, { timeout: 60000 });
  const rows = await page.$$eval('.generations tbody tr', (list) => list.length);
  check(rows >= 3, `the latest generations are listed (${rows} rows)`);
  check(await page.$eval('.reachability', (el) => el.textContent) === 'live', 'the page says the master is live');
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard.png` });

  // Master gone: the page says so and keeps its history.
  const before = await page.evaluate(() => window.bipedevoDashboard.history.generation.length);
  await ask('kill-master');
  await page.waitForFunction(() => document.querySelector('.reachability').textContent.startsWith('master unreachable'), null, { timeout: 20000 });
  const kept = await page.evaluate(() => window.bipedevoDashboard.history.generation.length);
  check(kept >= before, `"master unreachable" shown, the ${kept} generations it had are kept`);
  await ask('restart-master');
  await page.waitForFunction(() => document.querySelector('.reachability').textContent === 'live', null, { timeout: 30000 });
  await page.waitForFunction((n) => window.bipedevoDashboard.history.generation.length > n, kept, { timeout: 60000 });
  check(true, 'the page recovers when the master comes back, and the curves go on');

  // A generation's best in the replay.
  const generation = await page.$eval('.generations tbody tr', (row) => row.dataset.generation);
  await page.click('.generations tbody tr td');
  await page.waitForURL(`**/replay?generation=${generation}`, { timeout: 10000 });
  await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
  await page.waitForTimeout(400);
  const a = await canvasStats(page, '.stage canvas');
  check(a.differing > a.width * a.height * 0.05, `generation ${generation}'s best is drawn in the replay (${a.differing} pixels)`);
  await page.waitForTimeout(600);
  const b = await canvasStats(page, '.stage canvas');
  check(a.hash !== b.hash, 'the biped moves between two frames');
  const caption = await page.textContent('.caption');
  check(caption.includes(`generation ${generation} `), `the replay names its generation (${caption.slice(0, 90)})`);
  if (screenshots) await page.screenshot({ path: `${screenshots}/dashboard-replay.png` });

  // A generation that does not exist: the message names it.
  await page.goto(`${origin}/replay?generation=99999`);
  await page.waitForSelector('.problem', { timeout: 10000 });
  check((await page.textContent('.problem')).includes('99999'), 'a generation that is not done gets a message naming it');

  check(foreign.length === 0, `no request to any other host (${foreign.join(', ') || 'none'})`);
  const real = errors.filter((e) => !e.includes('404'));
  check(real.length === 0, `no console errors (${real.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
