// node replay_stills.mjs OUT_DIR FRAME REPLAY.html...: each replay (opened from file://, no
// network) posed at FRAME and photographed to OUT_DIR/NAME.png (NAME: the file's name).
import path from 'node:path';
import { launch, guardedPage } from '../tests/browser/browser.mjs';

const [out, frame, ...replays] = process.argv.slice(2);
const browser = await launch();
try {
  for (const replay of replays) {
    const { context, page, errors } = await guardedPage(browser, [], { width: 1100, height: 560 });
    await page.goto(`file://${path.resolve(replay)}?still`);
    await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
    await page.evaluate((f) => window.bipedevoReplay.seek(f), Number(frame));
    await page.waitForTimeout(500);
    await page.screenshot({ path: `${out}/${path.basename(replay, '.html')}.png` });
    await context.close();
    if (errors.length > 0) throw new Error(`${replay}: ${errors.join('; ')}`);
  }
} finally {
  await browser.close();
}
