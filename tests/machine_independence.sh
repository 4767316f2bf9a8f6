#!/usr/bin/env bash
# The trajectories that moved between machines (micp on TUM fr1/xyz, paper 001's fr1/xyz row; the
# template's PCL ICP on frames 0-44, a CI gate cell) must not depend on the CPU's instruction set, the
# thread count or the BLAS/LAPACK library: each is run with the libraries' defaults on 2 threads, and
# once more with all three changed at once (OpenCV's dispatch capped below AVX: no AVX-512, AVX2, FMA3
# or AVX kernels; the reference BLAS/LAPACK in place of the installed one; 1 thread), and each run must
# give the committed trajectory byte for byte (tests/reference/golden/, recorded at a clean revision).
# Two changes that each moved the bits would not cancel to the last bit, so the joint run stands for the
# three single ones; when it differs, each change is run alone to name the one at fault (all four
# variants every time with RGBD_MACHINE_INDEPENDENCE_EACH=1). Under valgrind (which hides AVX-512) the
# same trajectories came out, with no uninitialised read (README, "Same numbers on every machine").
# usage: machine_independence.sh RGBD_BENCH_BINARY WORK_DIR. Exit 77 = skipped (no shared data, not in CI).
set -euo pipefail
bin="$1"; work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"
data="${RGBD_BENCH_DATA:-$repo/../shared/datasets}"
golden="$here/reference/golden"
if [ ! -d "$data/tum_fr1_xyz" ]; then
  if [ "${CI:-}" = "true" ]; then echo "FAIL: tum_fr1_xyz not found under $data; CI=true requires it"; exit 1; fi
  echo "tum_fr1_xyz not found under $data (set RGBD_BENCH_DATA): skipped"; exit 77
fi
rm -rf "$work"; mkdir -p "$work"
# Every OpenCV dispatch group above SSE4.2 (the names OpenCV 4.6 accepts in OPENCV_CPU_DISABLE).
cv_cap="AVX512-SKX,AVX512-COMMON,AVX512-ICL,AVX512-CLX,AVX512-CNL,AVX512-KNL,AVX512-KNM,AVX512F,AVX2,FMA3,FP16,AVX"
ref_blas=""
for d in /usr/lib/x86_64-linux-gnu/blas /usr/lib/x86_64-linux-gnu/lapack; do [ -d "$d" ] && ref_blas="$ref_blas${ref_blas:+:}$d"; done
failed=0
# name, golden file, command (after the binary)
check() {
  local name="$1" gold="$2"; shift 2
  local variants=(default all_changed)
  [ "${RGBD_MACHINE_INDEPENDENCE_EACH:-}" = 1 ] && variants=(default cv_below_avx reference_blas one_thread)
  run_variants "$name" "$gold" "${variants[@]}" -- "$@" && return 0
  [ "${RGBD_MACHINE_INDEPENDENCE_EACH:-}" = 1 ] && return 0
  echo "$name: the run with every change differs; each change alone:"
  run_variants "$name" "$gold" cv_below_avx reference_blas one_thread -- "$@" || true
}
# run_variants NAME GOLD VARIANT... -- COMMAND: 0 when every variant gives the golden trajectory.
run_variants() {
  local name="$1" gold="$2"; shift 2
  local variants=() variant out differs=0
  while [ "$1" != "--" ]; do variants+=("$1"); shift; done; shift
  for variant in "${variants[@]}"; do
    out="$work/$name/$variant"; mkdir -p "$work/$name"
    local envs=() args=("$@") threads=2
    case "$variant" in
      cv_below_avx) envs=(OPENCV_CPU_DISABLE="$cv_cap") ;;
      reference_blas) [ -n "$ref_blas" ] || { echo "$name $variant: no reference BLAS/LAPACK installed, not run"; continue; }
                      envs=(LD_LIBRARY_PATH="$ref_blas") ;;
      one_thread) threads=1 ;;
      all_changed) envs=(OPENCV_CPU_DISABLE="$cv_cap"); threads=1
                   if [ -n "$ref_blas" ]; then envs+=(LD_LIBRARY_PATH="$ref_blas"); else echo "$name $variant: no reference BLAS/LAPACK installed, the run keeps the installed one"; fi ;;
    esac
    args+=(--threads "$threads")
    env "${envs[@]}" "$bin" "${args[@]}" --output "$out" >"$out.log" 2>&1 || { [ $? -eq 2 ] || { cat "$out.log"; exit 1; }; }
    if grep -q "unknown CPU feature" "$out.log"; then echo "FAIL: OpenCV did not take the cap: $(grep -m1 unknown "$out.log")"; exit 1; fi
    local traj
    traj=$(ls "$out"/trajectories/*.txt)
    if cmp -s "$traj" "$golden/$gold"; then
      echo "same: $name $variant"
    else
      echo "DIFFERS: $name $variant against $golden/$gold"
      /usr/bin/python3 "$repo/scripts/trajectories.py" diff "$out/trajectories" "$golden" --verbose | grep -F "$gold" || true
      failed=1; differs=1
    fi
  done
  return $differs
}
check micp_fr1_xyz micp__fr1_xyz__t2_r0.txt \
  --data-root "$data" run "$repo/experiments/paper001_micp.yaml" --profile fr1_xyz --quiet --force
check template_fr1_xyz_0_45 template_centroid_icp__tum_fr1_xyz__t2_r0.txt \
  run --quiet --method template_centroid_icp --dataset "$data/tum_fr1_xyz" --frames 0:45
[ "$failed" -eq 0 ] || { echo "FAIL: a trajectory depends on the machine or the libraries' kernels (see above)"; exit 1; }
echo "PASS"
