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
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$(nproc)"
# The harness layers' unit tests under ASan + UBSan first (any report fails them).
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ./build-fuzz/rgbd_tests_sanitized --gtest_brief=1
for target in tum_list trajectory redwood_log experiment; do
  work=build-fuzz/corpus_$target
  rm -rf "$work"
  mkdir -p "$work"
  cp fuzz/corpus/$target/* "$work"/
  log=build-fuzz/fuzz_$target.log
  # New inputs go to the scratch copy, the committed corpus stays as it is.
  if ! (cd build-fuzz && ./fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "corpus_$target" >"fuzz_$target.log" 2>&1); then
    echo "fuzz_$target: FAILED (see $log)"
    tail -40 "$log"
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  # Edges (cov) and features (ft) covered by the committed corpus alone, then at the end of the run.
  inited=$(grep -m1 'INITED' "$log" | grep -o 'cov: [0-9]* ft: [0-9]*' || true)
  final=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -o 'cov: [0-9]* ft: [0-9]*' || true)
  echo "fuzz_$target: $runs executions in ${seconds} s ($speed/s), corpus $(ls "$work" | wc -l) inputs," \
       "coverage ${inited:-?} from the committed corpus, ${final:-?} at the end, no crash"
done
rm -f /tmp/rgbd_fuzz_$$* 2>/dev/null || true
