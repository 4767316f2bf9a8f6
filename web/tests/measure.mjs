// Issue 54's measurement: a folder with 8 methods' meshes of one dataset (and the reference), each denser
// than the display budget, its page's size (report.html and the display copies it loads) and the time to
// the first drawn frame in the test's browser (headless Chromium, SwiftShader), over fresh page loads.
//   node measure.mjs RGBD_BENCH SCRATCH_DIR [LOADS] [STEP_M] [FACES]
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

import puppeteer from 'puppeteer-core';

import { launch } from './browser.mjs';
import { makeFixture } from './fixture.mjs';

const [bench, scratch, loads = '5', step = '0.015', faces = ''] = process.argv.slice(2);
const t0 = Date.now();
const f = makeFixture(bench, join(scratch, 'eight_meshes'),
  { meshes: 8, step: Number(step), faces: faces ? Number(faces) : null });
console.log(`fixture made in ${((Date.now() - t0) / 1000).toFixed(1)} s: ${f.report.trim()}`);
const review = join(f.results, 'review');
const copies = readdirSync(review).map((n) => statSync(join(review, n)).size);
const html = statSync(f.page).size, data = copies.reduce((a, b) => a + b, 0);
const mb = (b) => (b / 1e6).toFixed(2);
console.log(`page: report.html ${mb(html)} MB + ${copies.length} display copies ${mb(data)} MB`
  + ` = ${mb(html + data)} MB`);
const { browser, close } = await launch(puppeteer);
const times = [];
try {
  for (let i = 0; i < Number(loads); i++) {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(f.page).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 60000 });
    const r = await page.evaluate(() => ({
      first: window.rgbdReview.firstFrameMs,
      faces: window.rgbdReview.views().length,
      marks: performance.getEntriesByType('mark')
        .map((m) => `${m.name.replace('rgbd-review:', '')} ${m.startTime.toFixed(0)}`),
    }));
    times.push(r.first);
    const steps = r.marks.filter((m) => !m.includes('__')).join(', ');
    console.log(`load ${i + 1}: first drawn frame ${r.first.toFixed(0)} ms (${r.faces} views); ${steps}`);
    await page.close();
  }
} finally {
  await close();
}
times.sort((a, b) => a - b);
const ms = (t) => t.toFixed(0);
console.log(`first drawn frame: median ${ms(times[Math.floor(times.length / 2)])} ms, min ${ms(times[0])}, ` +
  `max ${ms(times[times.length - 1])} over ${times.length} loads`);
