#!/usr/bin/env bash
# Each method's cost against the sequence length (issue 55): the five seed methods and two baselines on one
# synthetic sequence rendered once (the desk scene, the hand-held walk around it) and read at 300, 1,000 and
# 2,000 frames, on 2 threads, each cell limited by cell_timeout_s; then `rgbd-bench scale-table` prints wall time
# per phase and peak heap per run with each one's fitted growth exponent against the frames. A benchmark, not a
# test: about 60 minutes on 2 vCPUs.
# Usage: bash scripts/scale.sh [OUT]   (default build/scale)
#   SCALE_FRAMES="300 1000 2000"  SCALE_TIMEOUT_S=300  SCALE_METHODS="sift_projection ..."  RGBD_BENCH=build/rgbd-bench
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/scale}
bench=${RGBD_BENCH:-build/rgbd-bench}
read -r -a sizes <<< "${SCALE_FRAMES:-300 1000 2000}"
read -r -a methods <<< "${SCALE_METHODS:-sift_projection sift_fpfh_icp surf_ndt harris_surf_constrained micp open3d_rgbd_odometry open3d_icp_point_to_plane}"
timeout_s=${SCALE_TIMEOUT_S:-300}
largest=$(printf '%s\n' "${sizes[@]}" | sort -n | tail -1)
[ -x "$bench" ] || { echo "scale: $bench not built (bash scripts/build.sh)"; exit 1; }
mkdir -p "$out"
{
  echo "# Written by scripts/scale.sh: one synthetic sequence of $largest frames, read at ${sizes[*]} frames."
  echo "name: scale"
  echo "seed: 1"
  echo "threads: [2]"
  echo "cell_timeout_s: $timeout_s"
  echo "allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}"
  echo "datasets:"
  for n in "${sizes[@]}"; do
    echo "  - {name: desk_n$n, synthetic: {scene: desk-7x10, sensor: kinect, trajectory: scan, frames: $largest, seed: 7}, frames: \"0:$n\"}"
  done
  echo "methods:"
  for m in "${methods[@]}"; do echo "  - method: $m"; done
} > "$out/scale.yaml"
started=$SECONDS
status=0
"$bench" run "$out/scale.yaml" --output "$out" --quiet --force || status=$?
[ "$status" -le 2 ] || exit "$status"   # 2: some cells failed or timed out; the table says which
echo "scale: $(( SECONDS - started )) s in all (rendering and the frame cache's first decode included)"
"$bench" scale-table "$out"
