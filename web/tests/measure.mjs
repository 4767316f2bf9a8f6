// Issue 54's measurement: a folder with 8 methods' meshes of one dataset (and the reference), each denser
// than the display budget, its page's size (report.html and the display copies it loads) and the time to
// the first drawn frame in the test's browser (headless Chromium, SwiftShader), over fresh page loads.
//   node measure.mjs RGBD_BENCH SCRATCH_DIR [LOADS] [STEP_M] [FACES]
// The first load is a fresh browser's (its GPU process and SwiftShader start with it); the others reuse it.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

import puppeteer from 'puppeteer-core';

import { launch } from './browser.mjs';
import { makeFixture } from './fixture.mjs';

const [bench, scratch, loads = '5', step = '0.015', faces = ''] = process.argv.slice(2);
const t0 = Date.now();
const folder = join(scratch, 'eight_meshes');
// RGBD_MEASURE_REUSE=1: measure the folder made last time again.
const f = process.env.RGBD_MEASURE_REUSE === '1'
  ? { results: join(folder, 'results'), page: join(folder, 'results', 'report.html'), report: 'reused' }
  : makeFixture(bench, folder, { meshes: 8, step: Number(step), faces: faces ? Number(faces) : null });
console.log(`fixture made in ${((Date.now() - t0) / 1000).toFixed(1)} s: ${f.report.trim()}`);
const review = join(f.results, 'review');
const copies = readdirSync(review).map((n) => statSync(join(review, n)).size);
const html = statSync(f.page).size, data = copies.reduce((a, b) => a + b, 0);
const mb = (b) => (b / 1e6).toFixed(2);
console.log(`page: report.html ${mb(html)} MB + ${copies.length} display copies ${mb(data)} MB`
  + ` = ${mb(html + data)} MB`);
/// CPU seconds (user + system) used so far by the browser and every process under it: what a page load
/// costs whatever else the machine runs (the wall time also waits for the other processes on the cores).
function browserCpu(root) {
  const tick = 100;  // USER_HZ on Linux
  const procs = readdirSync('/proc').filter((d) => /^\d+$/.test(d));
  const parent = new Map(), cpu = new Map();
  for (const p of procs) {
    try {
      const f = readFileSync(`/proc/${p}/stat`, 'utf8').split(') ')[1].split(' ');
      parent.set(p, f[1]);
      cpu.set(p, (Number(f[11]) + Number(f[12])) / tick);
    } catch { /* gone */ }
  }
  const under = (p) => {
    for (let q = p; q && q !== '1'; q = parent.get(q)) if (q === String(root)) return true;
    return false;
  };
  return [...cpu].filter(([p]) => under(p)).reduce((a, [, c]) => a + c, 0);
}

const { browser, close } = await launch(puppeteer);
const times = [], cpus = [];
try {
  for (let i = 0; i < Number(loads); i++) {
    const page = await browser.newPage();
    const cpu0 = browserCpu(browser.process().pid);
    await page.goto(pathToFileURL(f.page).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 60000 });
    const r = await page.evaluate(() => ({
      first: window.rgbdReview.firstFrameMs,
      faces: window.rgbdReview.views().length,
      marks: performance.getEntriesByType('mark')
        .map((m) => `${m.name.replace('rgbd-review:', '')} ${m.startTime.toFixed(0)}`),
    }));
    times.push(r.first);
    cpus.push(browserCpu(browser.process().pid) - cpu0);
    const steps = r.marks.filter((m) => !m.includes('__')).join(', ');
    console.log(`load ${i + 1}: first drawn frame ${r.first.toFixed(0)} ms (${r.faces} views), browser CPU ` +
      `${cpus[i].toFixed(2)} s; ${steps}`);
    await page.close();
  }
} finally {
  await close();
}
times.sort((a, b) => a - b);
cpus.sort((a, b) => a - b);
const ms = (t) => t.toFixed(0);
console.log(`first drawn frame: median ${ms(times[Math.floor(times.length / 2)])} ms, min ${ms(times[0])}, ` +
  `max ${ms(times[times.length - 1])} over ${times.length} loads; browser CPU per load: median ` +
  `${cpus[Math.floor(cpus.length / 2)].toFixed(2)} s; load average ${readFileSync('/proc/loadavg', 'utf8').split(' ')[0]}`);
