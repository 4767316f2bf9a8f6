import puppeteer from 'puppeteer-core';
import { launch } from './browser.mjs';
import { pathToFileURL } from 'node:url';
const { browser, close } = await launch(puppeteer);
for (let k = 0; k < 3; k++) {
const page = await browser.newPage();
await page.goto(pathToFileURL(process.argv[2]).href, { waitUntil: 'load' });
await page.waitForFunction(() => window.rgbdReview && window.rgbdReview.firstFrameMs !== null, { timeout: 60000 });
const marks = await page.evaluate(() => performance.getEntriesByType('mark').map((m) => `${m.name.replace('rgbd-review:', '').replace('synthetic_room__','').replace('__advancing_front','')} ${m.startTime.toFixed(0)}`).filter(m => !m.includes('method_')));
console.log(marks.join(' | '));
await page.close();
}
await close();
