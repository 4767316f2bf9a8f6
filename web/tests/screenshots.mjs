// Screenshots of report.html's two kinds of page region, for the README (docs/images/) and for looking:
// the leaderboard with its sections, and the 3D review panel (shaded and heatmap).
//   node screenshots.mjs PAGE.html OUT_DIR [PREFIX]
import { mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

import puppeteer from 'puppeteer-core';

import { launch } from './browser.mjs';

const [pagePath, out, prefix = 'review_page'] = process.argv.slice(2);
mkdirSync(out, { recursive: true });
const { browser, close } = await launch(puppeteer);
try {
  const page = await browser.newPage();
  page.on('console', (m) => console.log(`console ${m.type()}: ${m.text()}`));
  await page.goto(pathToFileURL(resolve(pagePath)).href, { waitUntil: 'load' });
  const review = await page.$('#rgbd-review');
  if (review) {
    await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 30000 });
    console.log(`first frame ${await page.evaluate(() => window.rgbdReview.firstFrameMs.toFixed(0))} ms`);
  }
  const board = await page.$('#leaderboard-section');
  await page.screenshot({ path: join(out, `${prefix}_leaderboard.png`), clip: await page.evaluate(() => {
    const r = document.querySelector('#leaderboard-section').getBoundingClientRect();
    return { x: 0, y: 0, width: 1400, height: Math.min(1400, r.bottom + window.scrollY + 20) };
  }) });
  if (board && review) {
    const section = await page.$('#sec-3d-review');
    await section.screenshot({ path: join(out, `${prefix}_3d.png`) });
    await page.click('input[name="review-mode"][value="heatmap"]');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await section.screenshot({ path: join(out, `${prefix}_3d_heatmap.png`) });
  }
  await page.screenshot({ path: join(out, `${prefix}_full.png`), fullPage: true });
} finally {
  await close();
}
