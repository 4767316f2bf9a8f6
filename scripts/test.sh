#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (unit tests, method accuracy tests on synthetic data and on
# ../shared/datasets, bad-input tests). Data root: $RGBD_BENCH_DATA, default ../shared/datasets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
