// Debian's Chromium, headless, through puppeteer-core (never a downloaded browser), and what the review
// page's checks read from it. Without a GPU, Chromium draws WebGL with SwiftShader, its software
// renderer, through ANGLE; since Chromium 137 it does so only when asked for (--enable-unsafe-swiftshader).
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const CHROMIUM = process.env.RGBD_CHROMIUM || '/usr/bin/chromium';

export const FLAGS = [
  '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',  // WebGL in software
  '--ignore-gpu-blocklist',
  '--no-sandbox',  // as root (CI runs as root), Chromium's sandbox refuses to start
  // A closed network: nothing may try to reach out (the test also fails on any request that is not file://).
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run', '--no-default-browser-check', '--disable-features=Translate,MediaRouter,OptimizationHints',
  // file:// pages may load the display copies beside them as <script src> (no flag needed for that).
];

export async function launch(puppeteer) {
  if (!existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} not found`);
  const profile = mkdtempSync(join(tmpdir(), 'rgbd-review-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM, headless: true, args: FLAGS, userDataDir: profile,
    defaultViewport: { width: 1400, height: 1000 },
  });
  const close = async () => {
    await browser.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { browser, close };
}

/// What a screenshot region holds: the fraction of pixels that are not the background (white), and how
/// many distinct colours (quantised to 5 bits per channel) it has. Read in the page itself, from the
/// screenshot's PNG, so that no image library is needed.
export async function regionStats(page, png) {
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    const colours = new Set();
    for (let i = 0; i < px.length; i += 4) {
      if (px[i] < 245 || px[i + 1] < 245 || px[i + 2] < 245) drawn++;
      colours.add(((px[i] >> 3) << 10) | ((px[i + 1] >> 3) << 5) | (px[i + 2] >> 3));
    }
    return { drawn: drawn / (px.length / 4), colours: colours.size, width: c.width, height: c.height };
  }, png);
}

/// The fraction of pixels that differ (by more than 24 in some channel) between two screenshots.
export async function changedFraction(page, a, b) {
  return page.evaluate(async (x, y) => {
    const read = async (data) => {
      const img = new Image();
      img.src = `data:image/png;base64,${data}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      c.getContext('2d').drawImage(img, 0, 0);
      return c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    };
    const p = await read(x), q = await read(y);
    let changed = 0;
    for (let i = 0; i < p.length; i += 4)
      if (Math.abs(p[i] - q[i]) > 24 || Math.abs(p[i + 1] - q[i + 1]) > 24 || Math.abs(p[i + 2] - q[i + 2]) > 24) changed++;
    return changed / (p.length / 4);
  }, a, b);
}
