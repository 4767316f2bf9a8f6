#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (unit tests, method accuracy tests on synthetic data and on
# ../shared/datasets, bad-input tests), then the CI regression gate. Data root: $RGBD_BENCH_DATA, default ../shared/datasets.
# Prints each phase's wall time at the end (the figures README's timing table quotes).
set -euo pipefail
cd "$(dirname "$0")/.."
phases=()
phase() { phases+=("$1: $(( SECONDS - phase_start )) s"); phase_start=$SECONDS; }
phase_start=$SECONDS
bash scripts/setup.sh
phase "packages"
bash scripts/build.sh
phase "build (every default target)"
# Under a virtual X display unless $DISPLAY names one that opens, so the mesh preview test renders (Open3D
# needs OpenGL). $DISPLAY alone is not trusted: a CI runner can set it to a server that is not running.
display_opens() {
  [ -n "${DISPLAY:-}" ] && python3 -c 'import ctypes, sys
x11 = ctypes.CDLL("libX11.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
sys.exit(0 if x11.XOpenDisplay(None) else 1)' 2>/dev/null
}
if ! display_opens && command -v xvfb-run >/dev/null; then
  [ -n "${DISPLAY:-}" ] && echo "test.sh: display $DISPLAY does not open; running ctest under xvfb-run"
  env -u DISPLAY xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
else
  ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
fi
phase "ctest"
# Under ASan + UBSan: the harness layers' unit tests, then the parsers under libFuzzer, 20 s each (fuzz/),
# from a committed corpus that holds what earlier 60 s runs found (merged with -merge=1, which keeps only
# inputs that add coverage): each run starts where the longer ones ended and explores on from there.
bash scripts/fuzz.sh 20
phase "sanitizer build, sanitized tests, fuzzers"
# The CI regression gate (experiments/ci.yaml vs results/baseline/ci.yaml), alone on the machine so its
# speedups are measured without the test suite competing for the cores.
./build/rgbd-bench run experiments/ci.yaml --output build/ci_gate --quiet --force  # measured afresh, never restored
./build/rgbd-bench check build/ci_gate results/baseline/ci.yaml
phase "CI gate"
echo "phase times on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs) family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | xargs) model $(grep -m1 '^model' /proc/cpuinfo | cut -d: -f2 | xargs):"
printf '  %s\n' "${phases[@]}"
echo "  total: $SECONDS s"
