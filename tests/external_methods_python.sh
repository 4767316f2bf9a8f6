#!/usr/bin/env bash
# The protocol end to end with a method in another language: examples/python_open3d (Open3D's RGB-D
# odometry from Python, Debian's python3-open3d) against the built-in open3d_rgbd_odometry baseline (the
# same library underneath) on the same frames, at 1 thread and at 2 (two Python worker processes): every
# pose within 1e-6 m and 1e-6 rad. On 20 fr1/xyz frames too (2 workers) when the shared data is there.
# Usage: external_methods_python.sh RGBD_BENCH SCRATCH_DIR   (exit 77: python3-open3d missing, not under CI)
set -euo pipefail
bin=$1
dir=$2
here=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$dir"
mkdir -p "$dir"
if ! /usr/bin/python3 -c "import open3d" 2>/dev/null; then
  echo "SKIP: python3-open3d is not installed (bash scripts/setup.sh)"
  [ "${CI:-}" = "true" ] && exit 1
  exit 77
fi
"$bin" generate --output "$dir/seq" --scene room-4x5 --frames 10 --seed 5 > /dev/null
datasets=("$dir/seq")
fr1="${RGBD_BENCH_DATA:-$here/../shared/datasets}/tum_fr1_xyz"
[ -d "$fr1" ] && datasets+=("$fr1")
i=0
for ds in "${datasets[@]}"; do
  frames=()
  [ "$ds" = "$fr1" ] && frames=(--frames 0:20)
  thread_counts=(1 2)
  [ "$ds" = "$fr1" ] && thread_counts=(2)  # real frames, two Python workers
  for threads in "${thread_counts[@]}"; do
    i=$((i + 1))
    "$bin" run --quiet --method open3d_rgbd_odometry --dataset "$ds" "${frames[@]}" --threads $threads --output "$dir/cpp$i" > "$dir/cpp$i.log" 2>&1
    "$bin" run --quiet --method "exec:/usr/bin/python3 $here/examples/python_open3d/rgbd_odometry.py" --dataset "$ds" \
      "${frames[@]}" --threads $threads --output "$dir/py$i" > "$dir/py$i.log" 2>&1 || { cat "$dir/py$i.log"; echo "FAIL: python run"; exit 1; }
    /usr/bin/python3 - "$(ls "$dir"/cpp$i/trajectories/*.txt)" "$(ls "$dir"/py$i/trajectories/*.txt)" "$(basename "$ds") threads=$threads" <<'PY'
import sys
import numpy as np
from scipy.spatial.transform import Rotation
a, b = (np.loadtxt(p, ndmin=2) for p in sys.argv[1:3])
assert a.shape == b.shape, f"{a.shape} vs {b.shape}"
dt = np.abs(a[:, 1:4] - b[:, 1:4]).max()
dr = max((Rotation.from_quat(x[4:8]).inv() * Rotation.from_quat(y[4:8])).magnitude() for x, y in zip(a, b))
print(f"{sys.argv[3]}: {len(a)} poses, max |dt| {dt:.2e} m, max rotation difference {dr:.2e} rad")
sys.exit(0 if dt <= 1e-6 and dr <= 1e-6 else 1)
PY
  done
done
echo "PASS"
