#!/usr/bin/env bash
# The main job on the embedded default: generates a synthetic RGB-D sequence (no download), runs every
# configured method on it and leaves results/default/ with runs.csv, pairs.csv, trajectories, meta.json
# and report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/rgbd-bench run experiments/default.yaml --output results/default
echo "report: results/default/report.md"
