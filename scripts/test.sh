#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (unit tests, method accuracy tests on synthetic data and on
# ../shared/datasets, bad-input tests), then the CI regression gate. Data root: $RGBD_BENCH_DATA, default ../shared/datasets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The CI regression gate (experiments/ci.yaml vs results/baseline/ci.yaml), alone on the machine so its
# speedups are measured without the test suite competing for the cores.
./build/rgbd-bench run experiments/ci.yaml --output build/ci_gate --quiet
./build/rgbd-bench check build/ci_gate results/baseline/ci.yaml
