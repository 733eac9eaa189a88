// Opens a --replay HTML file from disk with the network off, in Debian's Chromium: the WebGL
// canvas is drawn, the biped moves, the scrubber works, no request leaves the page, no console
// errors. node replay_test.mjs REPLAY.html [SCREENSHOT.png]
import { launch, guardedPage, canvasStats, check } from './browser.mjs';

const [file, screenshot] = process.argv.slice(2);
const browser = await launch();
try {
  const { context, page, foreign, errors } = await guardedPage(browser);
  await context.setOffline(true);
  const loading = Date.now();
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
  const loaded = Date.now() - loading;
  const count = await page.evaluate(() => window.bipedevoReplay.count);
  check(count > 100, `the replay holds ${count} frames`);

  await page.waitForTimeout(400);
  const first = await canvasStats(page, '.stage canvas');
  const area = first.width * first.height;
  check(first.differing > area * 0.05, `the canvas is drawn (${first.differing} of ${area} pixels differ from the background)`);
  const frameA = await page.evaluate(() => window.bipedevoReplay.frame());
  await page.waitForTimeout(700);
  const frameB = await page.evaluate(() => window.bipedevoReplay.frame());
  const second = await canvasStats(page, '.stage canvas');
  check(frameB > frameA, `playing advances the frames (${frameA} -> ${frameB})`);
  const drawn = await page.evaluate(() => new Promise((resolve) => {
    let n = 0;
    const start = performance.now();
    const tick = () => { if (performance.now() - start < 1000) { n++; requestAnimationFrame(tick); } else resolve(n); };
    requestAnimationFrame(tick);
  }));
  console.log(`measured: ${count} steps loaded in ${loaded} ms; ${drawn} frames drawn in 1 s (headless, software WebGL)`);
  check(second.hash !== first.hash, 'the picture changes while it plays (the biped moves)');

  await page.click('.play');  // pause
  const paused = await page.evaluate(() => window.bipedevoReplay.frame());
  await page.waitForTimeout(300);
  check(await page.evaluate(() => window.bipedevoReplay.frame()) === paused, 'pause stops it');
  await page.$eval('.scrub', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, Math.floor(count / 2));
  check(await page.evaluate(() => window.bipedevoReplay.frame()) === Math.floor(count / 2), 'the scrubber moves to a frame');
  const clock = await page.textContent('.clock');
  check(clock.includes(`step ${Math.floor(count / 2) + 1} /`), `the clock follows the scrubber (${clock})`);
  const charts = await page.$$eval('.charts canvas', (list) => list.length);
  check(charts >= 2, `the joint-angle and motor-output charts are drawn (${charts} canvases)`);
  if (screenshot) await page.screenshot({ path: screenshot });

  check(foreign.length === 0, `no request left the page (${foreign.join(', ') || 'none'})`);
  check(errors.length === 0, `no console errors (${errors.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
