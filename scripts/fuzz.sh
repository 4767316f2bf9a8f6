#!/usr/bin/env bash
# The sanitizer build (CMake preset `sanitize`: clang + ASan + UBSan, build-fuzz/): runs the harness
# layers' unit tests under the sanitizers (rgbd_tests_sanitized; fuzz/CMakeLists.txt says which), then
# each libFuzzer target for a fixed time from its committed corpus (fuzz/corpus/<target>/), printing
# executions per second. A crash,
# sanitizer report or foreign exception fails the script; libFuzzer leaves the input as
# build-fuzz/crash-* (turn it into a regression test). Usage: scripts/fuzz.sh [SECONDS per target, 60]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
. scripts/cmake_generator.sh
. scripts/compiler_cache.sh
# shellcheck disable=SC2046
cmake --preset sanitize $(cmake_generator build-fuzz) >/dev/null
cmake --build --preset sanitize -j"$(nproc)"
jobs=$(nproc)
# The harness layers' unit tests under ASan + UBSan first (any report fails them), in one gtest shard per
# core: the binary is single-threaded, and the shards split its tests without repeating one.
pids=()
for ((shard = 0; shard < jobs; ++shard)); do
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 GTEST_TOTAL_SHARDS=$jobs GTEST_SHARD_INDEX=$shard \
    ./build-fuzz/rgbd_tests_sanitized --gtest_brief=1 >"build-fuzz/sanitized_shard_$shard.log" 2>&1 &
  pids+=($!)
done
for ((shard = 0; shard < jobs; ++shard)); do
  if ! wait "${pids[$shard]}"; then
    echo "rgbd_tests_sanitized shard $shard of $jobs: FAILED"
    tail -60 "build-fuzz/sanitized_shard_$shard.log"
    exit 1
  fi
  grep -E '^\[  (PASSED|SKIPPED) ' "build-fuzz/sanitized_shard_$shard.log" | sed "s/^/shard $shard: /"
done

# One libFuzzer target: SECONDS from its committed corpus (copied, so new inputs go to the scratch copy),
# then its statistics; a crash or sanitizer report fails it.
fuzz_one() {
  local target=$1 work=build-fuzz/corpus_$1 log=build-fuzz/fuzz_$1.log
  rm -rf "$work"
  mkdir -p "$work"
  cp fuzz/corpus/$target/* "$work"/
  if ! (cd build-fuzz && ./fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "corpus_$target" >"fuzz_$target.log" 2>&1); then
    echo "fuzz_$target: FAILED (see $log)"
    tail -40 "$log"
    return 1
  fi
  local runs speed inited final
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  # Edges (cov) and features (ft) covered by the committed corpus alone, then at the end of the run.
  inited=$(grep -m1 'INITED' "$log" | grep -o 'cov: [0-9]* ft: [0-9]*' || true)
  final=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -o 'cov: [0-9]* ft: [0-9]*' || true)
  echo "fuzz_$target: $runs executions in ${seconds} s ($speed/s), corpus $(ls "$work" | wc -l) inputs," \
       "coverage ${inited:-?} from the committed corpus, ${final:-?} at the end, no crash"
}
# Each fuzzer is one process on one core: run as many at once as there are cores, each for its full time.
targets=(tum_list trajectory redwood_log experiment)
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  for target in "${targets[@]:i:jobs}"; do
    fuzz_one "$target" >"build-fuzz/fuzz_$target.summary" 2>&1 &
    pids+=($!)
  done
  status=0
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
  for target in "${targets[@]:i:jobs}"; do cat "build-fuzz/fuzz_$target.summary"; done
  [ "$status" -eq 0 ] || exit 1
done
rm -f /tmp/rgbd_fuzz_$$* 2>/dev/null || true
