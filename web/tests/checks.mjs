// The checks of issue 54 on one page in the browser; each returns the failures it found (strings), so that
// a planted defect can be shown to be caught by name.
import { readFileSync } from 'node:fs';

import { changedFraction, regionStats } from './browser.mjs';

const ATE = 'ATE RMSE [cm] (95% interval)';

async function leaderboard(page) {
  return page.$$eval('#leaderboard', (tables) => {
    const t = tables[0];
    if (!t) return null;
    const header = [...t.tHead.rows[0].cells].map((c) => c.textContent.replace(/\s+$/, ''));
    const rows = [...t.tBodies[0].rows].map((r) => ({
      method: r.dataset.method, dataset: r.dataset.dataset,
      cells: [...r.cells].map((c) => ({
        text: c.textContent, value: c.dataset.value === undefined ? null : Number(c.dataset.value),
      })),
    }));
    return { header, rows };
  });
}

const close = (a, b) => a !== null && b !== null && Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(b));
const cm = (m) => (m * 100).toFixed(2);

/// Every leaderboard number against summary.json: the serial cell's ATE and its interval, the pairs in the
/// bounds, frames per second per thread count, the speedup.
export function compareWithSummary(board, summary) {
  const failures = [];
  if (!board) return ['no leaderboard table (#leaderboard)'];
  const col = (name) => board.header.indexOf(name);
  if (col(ATE) < 0) return [`leaderboard has no column '${ATE}': ${board.header.join(' | ')}`];
  for (const row of board.rows) {
    const cells = summary.cells.filter((c) => c.method === row.method && c.dataset === row.dataset);
    if (!cells.length) {
      failures.push(`${row.method} / ${row.dataset}: in the leaderboard, not in summary.json`);
      continue;
    }
    const serial = cells.reduce((a, b) => (b.threads < a.threads ? b : a));
    const ate = serial.accuracy.ate_rmse_m, [lo, hi] = (serial.interval || {}).ate_rmse_m || [null, null];
    const cell = row.cells[col(ATE)];
    const want = `${cm(ate)}${lo !== null && hi !== null ? ` (${cm(lo)}-${cm(hi)})` : ''}`;
    if (!close(cell.value, ate * 100) || cell.text !== want)
      failures.push(`${row.method}: ATE cell '${cell.text}' (${cell.value}), summary.json ${want} (${ate * 100})`);
    const pairs = row.cells[col('pairs in bounds')].text;
    const inBounds = `${serial.accuracy.pairs_gt_ok} / ${serial.accuracy.pairs_with_gt}`;
    if (pairs !== inBounds) failures.push(`${row.method}: pairs '${pairs}', summary.json ${inBounds}`);
    for (const c of cells) {
      const k = col(`fps @${c.threads}t`);
      const fps = c.measured.frames_per_s.median;
      if (k < 0 || !close(row.cells[k].value, fps))
        failures.push(`${row.method}: fps @${c.threads}t ${k < 0 ? 'missing' : row.cells[k].value}, summary ${fps}`);
    }
    const sp = summary.speedups.find((s) => s.method === row.method && s.dataset === row.dataset);
    const k = board.header.findIndex((h) => h.startsWith('speedup'));
    if (sp && (k < 0 || !close(row.cells[k].value, sp.speedup)))
      failures.push(`${row.method}: speedup ${k < 0 ? 'missing' : row.cells[k].value} vs summary.json ${sp.speedup}`);
  }
  const inSummary = new Set(summary.cells.map((c) => `${c.method}/${c.dataset}`));
  if (board.rows.length !== inSummary.size)
    failures.push(`${board.rows.length} leaderboard rows, ${inSummary.size} in summary.json`);
  return failures;
}

/// Clicking the ATE header sorts the rows by ATE, ascending, then descending; the two orders differ.
export async function checkSorting(page) {
  const failures = [];
  const orders = [];
  for (const direction of ['ascending', 'descending']) {
    await page.evaluate((name) => {
      const th = [...document.querySelectorAll('#leaderboard thead th')].find((h) => h.textContent.startsWith(name));
      th.click();
    }, ATE);
    const board = await leaderboard(page);
    const k = board.header.indexOf(ATE);
    const values = board.rows.map((r) => r.cells[k].value);
    const sorted = [...values].sort((a, b) => (direction === 'ascending' ? a - b : b - a));
    if (values.join() !== sorted.join()) failures.push(`ATE not ${direction} after a click: ${values.join(', ')}`);
    orders.push(board.rows.map((r) => `${r.method}/${r.dataset}`).join());
  }
  if (orders[0] === orders[1]) failures.push('sorting by ATE did not reorder the rows');
  return failures;
}

async function viewBoxes(page) {
  return page.$$eval('#rgbd-review figure.view canvas', (cs) => cs.map((c) => {
    const r = c.getBoundingClientRect();
    return { x: r.x + window.scrollX, y: r.y + window.scrollY, width: r.width, height: r.height };
  }));
}

async function shot(page, box) {
  return page.screenshot({ clip: box, encoding: 'base64', captureBeyondViewport: true });
}

/// Every canvas draws: its screenshot region is not blank (some pixels not the background, many colours).
export async function checkCanvases(page) {
  const failures = [];
  const boxes = await viewBoxes(page);
  if (boxes.length < 2) failures.push(`${boxes.length} 3D views, expected the reference and two methods`);
  for (const [i, box] of boxes.entries()) {
    const s = await regionStats(page, await shot(page, box));
    if (s.drawn < 0.03 || s.colours < 4)
      failures.push(`view ${i} looks blank: ${(s.drawn * 100).toFixed(1)}% drawn, ${s.colours} colours`);
  }
  return failures;
}

/// A drag in one view turns it, and every other view then has the same camera matrix.
export async function checkLinkedCameras(page) {
  const failures = [];
  const before = await page.evaluate(() => window.rgbdReview.views().map((v) => v.matrix));
  const [box] = await viewBoxes(page);
  await page.evaluate((y) => window.scrollTo(0, y - 80), box.y);
  const [b] = await page.$$eval('#rgbd-review figure.view canvas',
    (cs) => cs.map((c) => c.getBoundingClientRect().toJSON()));
  const x0 = b.x + b.width / 2, y0 = b.y + b.height / 2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x0 + i * 12, y0 + i * 4);
  await page.mouse.up();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const after = await page.evaluate(() => window.rgbdReview.views().map((v) => v.matrix));
  const diff = (p, q) => Math.max(...p.map((v, k) => Math.abs(v - q[k])));
  if (diff(after[0], before[0]) < 1e-6) failures.push('the drag did not turn the first view');
  for (let i = 1; i < after.length; i++)
    if (diff(after[i], after[0]) > 1e-9)
      failures.push(`camera of view ${i} differs from the dragged view's by ${diff(after[i], after[0])}`);
  return failures;
}

/// The heatmap toggle changes the colours of a view whose mesh has errors.
export async function checkHeatmap(page) {
  const boxes = await viewBoxes(page);
  const box = boxes[boxes.length - 1];  // the last method: the largest error
  const before = await shot(page, box);
  await page.click('input[name="review-mode"][value="heatmap"]');
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const after = await shot(page, box);
  const changed = await changedFraction(page, before, after);
  const mode = await page.evaluate(() => window.rgbdReview.mode);
  const failures = [];
  if (mode !== 'heatmap') failures.push(`mode is '${mode}' after the heatmap toggle`);
  if (changed < 0.05) failures.push(`the heatmap toggle changed ${(changed * 100).toFixed(1)}% of the view's pixels`);
  return failures;
}

const INTERACTIONS = {
  sorting: checkSorting, canvases: checkCanvases, cameras: checkLinkedCameras, heatmap: checkHeatmap,
};

/// Loads the page from file:// and runs the checks: the console, the requests and the leaderboard always,
/// then those of `interactions` (all by default). Returns { failures, firstFrameMs, loadMs }.
export async function checkPage(browser, url, summaryPath, interactions = Object.keys(INTERACTIONS)) {
  const page = await browser.newPage();
  const failures = [];
  page.on('console', (m) => { if (m.type() === 'error') failures.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => failures.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) failures.push(`network request: ${r.url()}`);
  });
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  let firstFrameMs = null;
  try {
    await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 20000 });
    firstFrameMs = await page.evaluate(() => window.rgbdReview.firstFrameMs);
  } catch (e) {
    failures.push(`no first frame drawn within 20 s: ${e.message.split('\n')[0]}`);
  }
  const loadMs = Date.now() - t0;
  const summary = JSON.parse(readFileSync(summaryPath, 'utf8'));
  failures.push(...compareWithSummary(await leaderboard(page), summary));
  if (firstFrameMs !== null) for (const name of interactions) failures.push(...await INTERACTIONS[name](page));
  await page.close();
  return { failures, firstFrameMs, loadMs };
}
