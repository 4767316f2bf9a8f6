#!/usr/bin/env bash
# `rgbd-bench report` on a folder it can show only in part (issue 54): no runs.csv (so no summary.json), a
# mesh its index lists but the folder lacks, and a corrupt PLY. It must exit 0 with warnings, and the page
# must say what is missing where it would be. Prints PASS.
#   report_page_bad_input.sh RGBD_BENCH SCRATCH_DIR
set -euo pipefail
bench=$1 dir=$2
fail() { echo "FAIL: $*"; echo "--- stderr"; cat "$dir/err.txt"; exit 1; }
rm -rf "$dir"
mkdir -p "$dir/meshes"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 9\n' >"$dir/meshes/corrupt.ply"
cat >"$dir/meshes/index.json" <<'JSON'
{"datasets": {"room": {"methods": {"a": {"meshes": {"advancing_front": "meshes/gone.ply"}},
                                   "b": {"meshes": {"advancing_front": "meshes/corrupt.ply"}}}}}}
JSON
rc=0
"$bench" report "$dir" --no-plots >"$dir/out.txt" 2>"$dir/err.txt" || rc=$?
[ $rc -eq 0 ] || fail "report exited $rc"
page="$dir/report.html"
[ -s "$page" ] || fail "no report.html"
grep -q "warning: report.html: $dir/summary.json: not found" "$dir/err.txt" || fail "no warning for summary.json"
grep -q "meshes/gone.ply: not in this folder" "$dir/err.txt" || fail "no warning for the missing mesh"
grep -q "$dir/meshes/corrupt.ply: PLY header has no end_header" "$dir/err.txt" || fail "no warning for the corrupt PLY"
grep -q "No <code>summary.json</code> at <code>$dir/summary.json</code>" "$page" ||
  fail "the page does not say where summary.json would be"
grep -q "meshes/gone.ply: not in this folder" "$page" || fail "the page does not name the missing mesh"
grep -q "$dir/meshes/corrupt.ply: PLY header has no end_header" "$page" || fail "the page does not name the corrupt PLY"
! grep -qi "terminate\|traceback\|what():" "$dir/err.txt" || fail "a crash"
echo PASS
