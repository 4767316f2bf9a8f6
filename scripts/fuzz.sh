#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang + ASan + UBSan) in build-fuzz/ and runs each for a fixed
# time from its committed corpus (fuzz/corpus/<target>/), printing executions per second. A crash,
# sanitizer report or foreign exception fails the script; libFuzzer leaves the input as
# build-fuzz/crash-* (turn it into a regression test). Usage: scripts/fuzz.sh [SECONDS per target, 60]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake -S . -B build-fuzz -DRGBD_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang >/dev/null
cmake --build build-fuzz -j"$(nproc)"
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
  echo "fuzz_$target: $runs executions in ${seconds} s ($speed/s), corpus $(ls "$work" | wc -l) inputs, no crash"
done
rm -f /tmp/rgbd_fuzz_$$* 2>/dev/null || true
