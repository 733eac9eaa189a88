// What the browser tests share: Debian's Chromium through playwright-core (no browser download),
// with every request that is not to an allowed origin blocked and recorded, and console errors
// collected.
import { chromium } from 'playwright-core';

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
}

// A page that may only talk to `allowed` origins (none: file:// pages and data:/blob: only).
export async function guardedPage(browser, allowed = [], viewport = { width: 1280, height: 720 }) {
  const context = await browser.newContext({ viewport });
  const page = await context.newPage();
  const foreign = [];
  const errors = [];
  await context.route('**/*', (route) => {
    const url = new URL(route.request().url());
    const local = url.protocol === 'file:' || url.protocol === 'data:' || url.protocol === 'blob:' ||
      allowed.includes(url.origin);
    if (local) return route.continue();
    foreign.push(route.request().url());
    return route.abort();
  });
  page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  return { context, page, foreign, errors };
}

// Pixels of the canvas that differ from its background colour, and a digest of its content.
export async function canvasStats(page, selector = 'canvas') {
  return page.$eval(selector, (canvas) => {
    const copy = document.createElement('canvas');
    copy.width = canvas.width; copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const data = context.getImageData(0, 0, copy.width, copy.height).data;
    const background = [data[0], data[1], data[2]];
    let differing = 0, hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - background[0]) + Math.abs(data[i + 1] - background[1]) + Math.abs(data[i + 2] - background[2]) > 24) differing++;
      hash = (hash * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) >>> 0;
    }
    return { width: copy.width, height: copy.height, differing, hash };
  });
}

export function check(condition, message) {
  if (!condition) throw new Error(`FAIL: ${message}`);
  console.log(`ok: ${message}`);
}
