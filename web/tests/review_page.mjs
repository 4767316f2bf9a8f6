// CTest web.review_page_in_chromium: report.html in a real browser (issue 54). On a fresh two-method folder
// (fixture.mjs) the page must load from file:// with no console error and no network request, show the
// leaderboard with summary.json's numbers, reorder it when sorted by ATE, draw every 3D view, give every
// view the dragged view's camera matrix, and change colours on the heatmap toggle. Then two planted defects
// must each fail it: a console error, and cameras left unlinked.
//   node review_page.mjs RGBD_BENCH SCRATCH_DIR
// Exit 0 and "PASS"; 77 (skipped) without Chromium, except under CI=true, where that is a failure.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

import { CHROMIUM, launch } from './browser.mjs';
import { checkPage } from './checks.mjs';
import { makeFixture } from './fixture.mjs';

function unavailable(why) {
  console.log(`review page test not run: ${why}`);
  if (process.env.CI === 'true') {
    console.log('FAIL: CI must run it (scripts/setup.sh installs chromium; CTest web.npm_ci installs puppeteer-core)');
    process.exit(1);
  }
  process.exit(77);
}

/// A copy of the page with `script` run first in its body: the planted defects.
function planted(page, name, script) {
  const html = readFileSync(page, 'utf8').replace('<body>', `<body>\n<script>${script}</script>`);
  const out = page.replace(/report\.html$/, `report_planted_${name}.html`);
  writeFileSync(out, html);
  return pathToFileURL(out).href;
}

async function main() {
  const [bench, scratch] = process.argv.slice(2);
  if (!bench || !scratch) throw new Error('usage: node review_page.mjs RGBD_BENCH SCRATCH_DIR');
  let puppeteer;
  try {
    puppeteer = (await import('puppeteer-core')).default;
  } catch (e) {
    unavailable(`puppeteer-core not installed (npm ci in web/): ${e.message.split('\n')[0]}`);
  }
  const started = Date.now();
  let session;
  try {
    session = await launch(puppeteer);
  } catch (e) {
    unavailable(`${CHROMIUM} cannot start: ${e.message.split('\n')[0]}`);
  }
  const launched = Date.now();
  const fixture = makeFixture(bench, join(scratch, 'two_methods'));
  const made = Date.now();
  const failures = [];
  try {
    const real = await checkPage(session.browser, pathToFileURL(fixture.page).href, fixture.summary);
    for (const f of real.failures) failures.push(`the page: ${f}`);
    console.log(`first drawn frame ${real.firstFrameMs?.toFixed(0)} ms after navigation; checked in ${real.loadMs} ms`);
    // Planted defects: the same checks must catch each.
    const error = await checkPage(session.browser, planted(fixture.page, 'console_error', "console.error('planted')"),
      fixture.summary, []);
    if (!error.failures.some((f) => f.includes('console error: planted')))
      failures.push(`a planted console error was not caught (${error.failures.join('; ') || 'no failure'})`);
    const unlink = "addEventListener('load', () => { const l = document.getElementById('review-link');" +
      " l.checked = false; l.dispatchEvent(new Event('change', { bubbles: true })); });";
    const unlinked = await checkPage(session.browser, planted(fixture.page, 'unlinked', unlink), fixture.summary,
      ['cameras']);
    if (!unlinked.failures.some((f) => f.includes('differs from the dragged view')))
      failures.push(`planted unlinked cameras were not caught (${unlinked.failures.join('; ') || 'no failure'})`);
    else {
      const caught = unlinked.failures.find((f) => f.includes('differs'));
      console.log(`planted defects caught: ${error.failures[0]}; ${caught}`);
    }
  } finally {
    await session.close();
  }
  const s = (a, b) => ((b - a) / 1000).toFixed(1);
  console.log(`browser start ${s(started, launched)} s, fixture ${s(launched, made)} s, `
    + `checks ${s(made, Date.now())} s`);
  for (const f of failures) console.log(`FAIL: ${f}`);
  console.log(failures.length ? 'FAIL' : 'PASS');
  process.exit(failures.length ? 1 : 0);
}

main().catch((e) => {
  console.log(`FAIL: ${e.stack || e}`);
  process.exit(1);
});
