#!/usr/bin/env bash
# The main job (README): the embedded default, no download. Installs what is missing, builds the
# rgbd-bench executable only (scripts/test.sh builds the tests), generates a synthetic RGB-D sequence with
# exact ground truth, runs every paper method and the strongest baselines on it at 1 and 2 threads
# (experiments/default.yaml), draws the plots, prints the leaderboard and the path of the review page
# (report.html). A second run reuses the build and the generated data, so it takes the run's time alone.
#   bash scripts/main_job.sh [RESULTS_FOLDER]     (default results/default)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/cmake_generator.sh
OUT="${1:-results/default}"
fail() { echo "main job: $*" >&2; exit 1; }
timings=()
step() {  # step NAME COMMAND...: runs it, records its wall time
  local name="$1" t0 ms
  shift
  echo "== $name"
  t0=$(date +%s%N)
  "$@"
  ms=$((($(date +%s%N) - t0) / 1000000))
  timings+=("$(printf '%-10s %4d.%01d s' "$name" $((ms / 1000)) $((ms % 1000 / 100)))")
}
configure() {
  mkdir -p build
  local generator
  generator=$(cmake_generator build)
  # shellcheck disable=SC2086
  cmake --preset release $generator >build/configure.log 2>&1 ||
    fail "CMake configure failed: $(grep -m1 -A2 'CMake Error' build/configure.log | tr '\n' ' ') (full log: build/configure.log)"
}
build() {
  cmake --build --preset release -j"$(nproc)" --target rgbd-bench >build/build.log 2>&1 ||
    fail "the build failed: $(grep -m1 -E 'error|No space left' build/build.log) (full log: build/build.log)"
}
run() {  # exit 2: some runs failed; they are marked in runs.csv and the job goes on to show them
  local rc=0
  ./build/rgbd-bench run experiments/default.yaml --output "$OUT" --quiet --force || rc=$?
  [ $rc -eq 0 ] || [ $rc -eq 2 ] || fail "the run stopped (exit $rc); the message above says why"
}
# The results folder must be writable before minutes are spent building.
mkdir -p "$OUT" 2>/dev/null && [ -w "$OUT" ] ||
  fail "cannot write to '$OUT': give a writable folder (bash scripts/main_job.sh FOLDER) or fix its permissions"
need_mib=300
[ -x build/rgbd-bench ] || need_mib=3000  # a first build needs about 3 GiB (objects of PCL / Open3D / CGAL code)
free_kib=$(df -Pk . | awk 'NR==2 {print $4}')
[ "$free_kib" -ge $((need_mib * 1024)) ] ||
  fail "only $((free_kib / 1024)) MiB free here, the job needs about $need_mib MiB: free some disk space"
step packages bash scripts/setup.sh main
step configure configure
step build build
step run run
step plots ./build/rgbd-bench report "$OUT"
echo
./build/rgbd-bench leaderboard "$OUT"
echo
echo "time per step:"
printf '  %s\n' "${timings[@]}"
echo
# The review page: the leaderboard, report.md's sections and the plots, opened from disk (no server).
echo "review page: $(cd "$OUT" && pwd)/report.html"
