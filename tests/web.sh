#!/usr/bin/env bash
# The review page's web part (web/, docs/review-page.md), in three CTests:
#   web.sh npm-ci  WEB BUILD_WEB          web/'s packages from its lockfile (npm ci) into BUILD_WEB
#   web.sh bundle  WEB BUILD_WEB          the committed web/dist/ equals a fresh esbuild build, byte for byte
#   web.sh browser WEB BUILD_WEB BENCH    report.html in Debian's Chromium (web/tests/review_page.mjs)
# The sources are copied into BUILD_WEB each time, so every test sees the tree as it is. Without npm, node
# or the installed packages a test says why and is skipped (exit 77), except under CI=true, where that is a
# failure: CI installs Chromium (scripts/setup.sh) and has npm.
set -euo pipefail
what=$1 web=$(readlink -f "$2") out=$3
unavailable() {
  echo "web test not run: $1"
  if [ "${CI:-}" = "true" ]; then echo "FAIL: CI must run it"; exit 1; fi
  exit 77
}
copy_sources() {
  mkdir -p "$out"
  rm -rf "$out/src" "$out/tests"
  cp "$web/package.json" "$web/package-lock.json" "$web/build.mjs" "$out/"
  cp -r "$web/src" "$web/tests" "$out/"
}
command -v node >/dev/null || unavailable "no node on PATH (the machine's Node.js; never apt-get install npm)"
case "$what" in
  npm-ci)
    command -v npm >/dev/null || unavailable "no npm on PATH"
    copy_sources
    start=$(date +%s%N)
    (cd "$out" && npm ci --no-audit --no-fund --loglevel=error) || unavailable "npm ci failed (no registry?)"
    echo "npm ci: $((($(date +%s%N) - start) / 1000000)) ms"
    echo PASS ;;
  bundle)
    [ -x "$out/node_modules/.bin/esbuild" ] || unavailable "$out/node_modules: not installed (CTest web.npm_ci)"
    copy_sources
    rm -rf "$out/dist"
    (cd "$out" && node build.mjs "$out/dist")
    for f in page.css tables.js review.js; do
      cmp "$out/dist/$f" "$web/dist/$f" ||
        { echo "FAIL: web/dist/$f is not what web/src builds to (cd web && npm ci && node build.mjs)"; exit 1; }
    done
    echo "web/dist: $(stat -c %s "$web/dist/review.js") bytes of review.js, the same as built from the lockfile"
    echo PASS ;;
  browser)
    [ -d "$out/node_modules/puppeteer-core" ] || unavailable "$out/node_modules: not installed (CTest web.npm_ci)"
    copy_sources
    node "$out/tests/review_page.mjs" "$(readlink -f "$4")" "$out/scratch" ;;
  *) echo "usage: web.sh npm-ci|bundle|browser WEB BUILD_WEB [RGBD_BENCH]" >&2; exit 2 ;;
esac
