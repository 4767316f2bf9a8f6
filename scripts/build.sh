#!/usr/bin/env bash
# Configures and builds rgbd-bench in Release (-O2) into build/. Incremental after the first run.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
