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

/// Screenshots read in the page itself (the PNG drawn into a 2D canvas), so that no image library is needed.
/// With one PNG: the fraction of its pixels that are not the background (white) and how many distinct
/// colours (5 bits per channel) it has. With two: the fraction of pixels that differ by more than 24 in
/// some channel.
async function readShots(page, a, b = null) {
  return page.evaluate(async (x, y) => {
    const read = async (data) => {
      const img = new Image();
      img.src = `data:image/png;base64,${data}`;
      await img.decode();
      const c = document.createElement('canvas');
      [c.width, c.height] = [img.width, img.height];
      c.getContext('2d').drawImage(img, 0, 0);
      return c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    };
    const p = await read(x), q = y ? await read(y) : null;
    let count = 0;
    const colours = new Set();
    for (let i = 0; i < p.length; i += 4) {
      if (q) count += [0, 1, 2].some((k) => Math.abs(p[i + k] - q[i + k]) > 24);
      else count += p[i] < 245 || p[i + 1] < 245 || p[i + 2] < 245;
      colours.add(((p[i] >> 3) << 10) | ((p[i + 1] >> 3) << 5) | (p[i + 2] >> 3));
    }
    return { fraction: count / (p.length / 4), colours: colours.size };
  }, a, b);
}

export async function regionStats(page, png) {
  const s = await readShots(page, png);
  return { drawn: s.fraction, colours: s.colours };
}

export async function changedFraction(page, a, b) {
  return (await readShots(page, a, b)).fraction;
}
