// node screenshots.mjs DASHBOARD_URL OUT_DIR GENERATIONS: photographs the dashboard once the run
// has completed GENERATIONS generations, then the latest generation's best in the replay.
import { launch, guardedPage } from '../tests/browser/browser.mjs';

const [url, out, generations] = process.argv.slice(2);
const browser = await launch();
try {
  const { page } = await guardedPage(browser, [new URL(url).origin], { width: 1400, height: 900 });
  await page.goto(url);
  await page.waitForFunction((n) => window.bipedevoDashboard?.history.generation.length >= n, Number(generations),
    { timeout: 600000 });
  await page.waitForTimeout(1200);
  await page.screenshot({ path: `${out}/dashboard.png` });
  await page.click('.generations tbody tr td');
  await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
  await page.waitForTimeout(2500);
  await page.screenshot({ path: `${out}/dashboard-replay.png` });
} finally {
  await browser.close();
}
