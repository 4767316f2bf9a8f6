#!/usr/bin/env bash
# Configures and builds rgbd-bench in Release (-O2) into build/. Incremental after the first run.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/cmake_generator.sh
. scripts/compiler_cache.sh
# shellcheck disable=SC2046  # the generator arguments are one or two words, or none
cmake --preset release $(cmake_generator build) >/dev/null
cmake --build --preset release -j"$(nproc)"
