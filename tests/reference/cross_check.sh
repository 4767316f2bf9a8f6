#!/usr/bin/env bash
# Runs sift_projection on a slice of TUM fr1/xyz and on a synthetic sequence, then checks that
# `rgbd-bench evaluate` (C++/Eigen) and tum_metrics_reference.py (numpy) print identical ATE/RPE lines.
# usage: cross_check.sh RGBD_BENCH_BINARY WORK_DIR. Exit 77 = skipped (no shared data, not in CI).
set -euo pipefail
bin="$1"; work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
data="${RGBD_BENCH_DATA:-$here/../../../shared/datasets}"
py=/usr/bin/python3
"$py" -c "import numpy" 2>/dev/null || { echo "numpy missing for $py (scripts/setup.sh installs python3-numpy)"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
check() {  # gt est
  "$bin" evaluate "$1" "$2" > "$work/cpp.txt"
  "$py" "$here/tum_metrics_reference.py" "$1" "$2" > "$work/py.txt"
  diff "$work/cpp.txt" "$work/py.txt" || { echo "MISMATCH for $2"; exit 1; }
  echo "identical: $(grep -c . "$work/cpp.txt") lines for $2 ($(grep 'ate.rmse' "$work/cpp.txt"))"
}
"$bin" generate --output "$work/synth" --scene room-4x5 --trajectory robot --frames 40 --seed 4 >/dev/null
"$bin" run --quiet --method sift_projection --dataset "$work/synth" --output "$work/run_synth" >/dev/null
check "$work/synth/groundtruth.txt" "$work/run_synth/trajectories/sift_projection__synth__t1_r0.txt"
if [ -d "$data/tum_fr1_xyz" ]; then
  "$bin" run --quiet --threads 2 --method sift_projection --param estimator=rigid --frames 0:90 \
    --dataset "$data/tum_fr1_xyz" --output "$work/run_fr1" >/dev/null
  check "$data/tum_fr1_xyz/groundtruth.txt" "$work/run_fr1/trajectories/sift_projection__tum_fr1_xyz__t2_r0.txt"
elif [ "${CI:-}" = "true" ]; then
  echo "tum_fr1_xyz not found under $data; CI=true requires it"; exit 1
else
  echo "tum_fr1_xyz not found under $data (set RGBD_BENCH_DATA): skipped the real-data check"; exit 77
fi
