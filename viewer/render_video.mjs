// Renders a replay page to an MP4 or GIF without a display: Debian's Chromium (headless, through
// playwright-core) poses each frame, a screenshot of it goes to ffmpeg's stdin. Called by
// `bipedevo-worker --eval G --video OUT` (worker/video.cpp), which names every argument.
import { spawn } from 'node:child_process';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';

const { values } = parseArgs({
  options: {
    page: { type: 'string' }, out: { type: 'string' }, width: { type: 'string' }, height: { type: 'string' },
    fps: { type: 'string' }, frames: { type: 'string' }, 'time-step': { type: 'string' },
  },
});
const width = Number(values.width), height = Number(values.height), fps = Number(values.fps);
const frames = Number(values.frames), timeStep = Number(values['time-step']);
const gif = values.out.endsWith('.gif');

const encode = gif
  ? ['-vf', 'split[a][b];[a]palettegen=max_colors=32:stats_mode=diff[p];[b][p]paletteuse=dither=none:diff_mode=rectangle', '-loop', '0']
  : ['-c:v', 'libx264', '-pix_fmt', 'yuv420p', '-preset', 'veryfast', '-crf', '26', '-movflags', '+faststart'];
const ffmpeg = spawn('ffmpeg', ['-loglevel', 'error', '-y', '-f', 'image2pipe', '-framerate', String(fps), '-i', '-',
  ...encode, '-r', String(fps), values.out], { stdio: ['pipe', 'inherit', 'inherit'] });
const ffmpegDone = new Promise((resolve, reject) => {
  ffmpeg.on('error', (error) => reject(new Error(`cannot start ffmpeg: ${error.message}`)));
  ffmpeg.on('exit', (code) => (code === 0 ? resolve() : reject(new Error(`ffmpeg exited with ${code}`))));
});

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const context = await browser.newContext({ viewport: { width, height } });
  // The page is self-contained: nothing may leave it.
  await context.route('**/*', (route) => (route.request().url().startsWith('file:') ? route.continue() : route.abort()));
  const page = await context.newPage();
  await page.goto(`file://${values.page}?capture${gif ? '&plain' : ''}`);
  await page.waitForFunction(() => window.bipedevoReplay !== undefined, null, { timeout: 30000 });
  const count = await page.evaluate(() => window.bipedevoReplay.count);
  for (let k = 0; k < frames; ++k) {
    const step = Math.min(count - 1, Math.round(k / fps / timeStep));
    await page.evaluate(([s, snap]) => window.bipedevoReplay.seek(s, snap), [step, k === 0]);
    const png = await page.screenshot({ type: 'png' });
    if (!ffmpeg.stdin.write(png)) await new Promise((resolve) => ffmpeg.stdin.once('drain', resolve));
    if (k % 100 === 99) process.stderr.write(`video: ${k + 1} / ${frames} frames\n`);
  }
  ffmpeg.stdin.end();
  await ffmpegDone;
} catch (error) {
  ffmpeg.kill();
  console.error(`video: ${error.message}`);
  process.exitCode = 1;
} finally {
  await browser.close();
}
