// Builds web/dist/ from web/src/: two classic (IIFE) scripts, since browsers refuse ES modules from file://,
// and the style sheet. Only what the sources import of three.js is bundled. Deterministic: the same
// lockfile gives the same bytes (CTest web.bundle_matches_lockfile).
//   node build.mjs [OUT_DIR]   (default: dist)
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || join(here, 'dist');
const common = { bundle: true, minify: true, format: 'iife', target: ['es2020'], legalComments: 'eof', charset: 'utf8',
  logLevel: 'warning' };
await build({ ...common, entryPoints: [join(here, 'src/tables_main.js')], outfile: join(out, 'tables.js') });
await build({ ...common, entryPoints: [join(here, 'src/review_main.js')], outfile: join(out, 'review.js') });
await build({ ...common, format: undefined, entryPoints: [join(here, 'src/page.css')],
  outfile: join(out, 'page.css') });
