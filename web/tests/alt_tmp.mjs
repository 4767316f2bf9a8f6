import puppeteer from 'puppeteer-core';
import { launch } from './browser.mjs';
import { pathToFileURL } from 'node:url';
const pages = process.argv.slice(2);
const res = Object.fromEntries(pages.map(p => [p, []]));
for (let k = 0; k < 3; k++) for (const p of pages) {
  const { browser, close } = await launch(puppeteer);
  for (let w = 0; w < 2; w++) {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(p).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 60000 });
    res[p].push((w ? 'warm ' : 'cold ') + (await page.evaluate(() => window.rgbdReview.firstFrameMs)).toFixed(0));
    await page.close();
  }
  await close();
}
console.log(res);
