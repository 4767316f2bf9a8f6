#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (unit tests, method accuracy tests on synthetic data and on
# ../shared/datasets, bad-input tests), then the CI regression gate. Data root: $RGBD_BENCH_DATA, default ../shared/datasets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# Under a virtual X display where there is none, so the mesh preview test renders (Open3D needs OpenGL).
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
else
  ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
fi
# Under ASan + UBSan: the harness layers' unit tests, then the parsers under libFuzzer, 60 s each (fuzz/).
bash scripts/fuzz.sh 60
# The CI regression gate (experiments/ci.yaml vs results/baseline/ci.yaml), alone on the machine so its
# speedups are measured without the test suite competing for the cores.
./build/rgbd-bench run experiments/ci.yaml --output build/ci_gate --quiet --force  # measured afresh, never restored
./build/rgbd-bench check build/ci_gate results/baseline/ci.yaml
