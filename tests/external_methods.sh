#!/usr/bin/env bash
# Methods from outside the tree (docs/external-methods.md), as a user runs them:
#   0. the minimal Python method printed in docs/external-methods.md runs;
#   1. the template method in-tree, as a plug-in, through the subprocess protocol (rgbd-bench serve) and
#      as an isolated plug-in gives byte-identical trajectories, at 1 and 2 threads (2 worker processes);
#   2. `methods --plugin` prints the plug-in's parameters and a bad value is refused like a built-in's;
#   3. a plug-in of another ABI version is refused in one line;
#   4. a child that hangs, dies, prints garbage or a non-rigid matrix fails only its own pair, with the
#      reason in pairs.csv, and a fresh child takes the next pair;
#   5. a plug-in that segfaults in register_pair fails only that pair under --isolate; without it the
#      process dies, the cells finished before it are kept, and a rerun with --isolate completes.
# Usage: external_methods.sh RGBD_BENCH PLUGIN_DIR SCRATCH_DIR
set -euo pipefail
bin=$1
plugins=$2
dir=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
export RGBD_BENCH_EXE=$bin

"$bin" generate --output "$dir/seq" --scene room-4x5 --frames 8 --seed 3 > /dev/null

# 1. Three ways, one trajectory.
run_one() {  # out method [threads]
  local rc=0
  "$bin" run --quiet --method "$2" --dataset "$dir/seq" --output "$dir/$1" --threads "${3:-1}" > "$dir/$1.log" 2>&1 || rc=$?
  [ "$rc" -eq 0 ] || { cat "$dir/$1.log"; fail "run $2 exited $rc"; }
}
run_one intree template_centroid_icp
run_one plugin "plugin:$plugins/librgbd_template_plugin.so"
run_one exec "exec:$bin serve template_centroid_icp"
run_one exec2 "exec:$bin serve template_centroid_icp" 2
run_one intree2 template_centroid_icp 2
"$bin" run --quiet --isolate --method "plugin:$plugins/librgbd_template_plugin.so" --dataset "$dir/seq" \
  --output "$dir/isolated" > "$dir/isolated.log" 2>&1 || { cat "$dir/isolated.log"; fail "isolated run"; }
ref=$(ls "$dir"/intree/trajectories/*.txt)
for way in plugin exec isolated; do
  cmp "$ref" "$(ls "$dir"/$way/trajectories/*.txt)" || fail "$way trajectory differs from the in-tree one"
done
cmp "$(ls "$dir"/intree2/trajectories/*.txt)" "$(ls "$dir"/exec2/trajectories/*.txt)" ||
  fail "two worker processes give another trajectory than two threads in-tree"
echo "three ways: byte-identical trajectories (in-tree, plug-in, subprocess, isolated; 2 workers too)"

# 1b. The minimal Python method of docs/external-methods.md runs as printed there.
/usr/bin/python3 - "$here/../docs/external-methods.md" "$dir/minimal.py" <<'PY'
import re, sys
code = re.search(r"```python\n(.*?)```", open(sys.argv[1]).read(), re.S).group(1)
open(sys.argv[2], "w").write(code)
PY
run_one minimal "exec:/usr/bin/python3 $dir/minimal.py"
/usr/bin/python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); sys.exit(0 if r and all(x['method_ok']=='1' for x in r) else 1)" \
  "$dir/minimal/pairs.csv" || fail "the documented minimal method did not register every pair"
echo "the documented minimal method ran"

# 2. Parameters from the plug-in, validated by the harness.
"$bin" methods --plugin "$plugins/librgbd_template_plugin.so" > "$dir/methods.txt"
grep -q "max_correspondence_distance (double, default" "$dir/methods.txt" || { cat "$dir/methods.txt"; fail "no parameter table"; }
set +e
builtin=$("$bin" run --quiet --method template_centroid_icp --param pixel_stride=0 --dataset "$dir/seq" --output "$dir/bad1" 2>&1)
plugin=$("$bin" run --quiet --method "plugin:$plugins/librgbd_template_plugin.so" --param pixel_stride=0 --dataset "$dir/seq" --output "$dir/bad2" 2>&1)
set -e
echo "built-in: $builtin"
echo "plug-in:  $plugin"
[[ "$builtin" == *"out of range"* && "$plugin" == *"out of range"* ]] || fail "a bad value was not refused"
[ "${builtin#*parameter}" = "${plugin#*parameter}" ] || fail "the plug-in's refusal differs from the built-in's"

# 3. Another ABI version: one line.
set +e
abi=$("$bin" methods --plugin "$plugins/librgbd_bad_abi_plugin.so" 2>&1); rc=$?
set -e
echo "ABI: $abi"
[ "$rc" -eq 1 ] && [ "$(echo "$abi" | wc -l)" -eq 1 ] && [[ "$abi" == *"ABI version 99; this rgbd-bench supports version 1"* ]] ||
  fail "ABI mismatch not refused in one line"

# 4. Misbehaving children fail only their own pair.
pair_failures() {  # results folder -> "target:failure" per failed pair
  /usr/bin/python3 - "$1/pairs.csv" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    if r["method_ok"] != "1":
        print(r["target"] + ":" + r["failure"])
PY
}
for mode in hang die garbage nonrigid; do
  set +e
  "$bin" run --quiet --method "exec:/usr/bin/python3 $here/external/misbehaving_method.py" --param mode=$mode \
    --param at=3 --param exec.timeout_s=2 --dataset "$dir/seq" --output "$dir/$mode" > "$dir/$mode.log" 2>&1
  set -e
  failures=$(pair_failures "$dir/$mode")
  echo "$mode: $failures"
  [ "$(echo "$failures" | wc -l)" -eq 1 ] && [[ "$failures" == 3:* ]] || { cat "$dir/$mode.log"; fail "$mode: not exactly pair 3 failed"; }
done
[[ "$(pair_failures "$dir/hang")" == *"did not answer within 2 s"* ]] || fail "hang: reason"
[[ "$(pair_failures "$dir/die")" == *"exited with status 7"* ]] || fail "die: reason"
[[ "$(pair_failures "$dir/garbage")" == *"not a JSON object"* ]] || fail "garbage: reason"
[[ "$(pair_failures "$dir/nonrigid")" == *"not a rigid transform"* ]] || fail "nonrigid: reason"

# 5. A segfault in a plug-in: isolated, one pair; in-process, the cell (and process), then resumed.
"$bin" run --quiet --isolate --method "plugin:$plugins/librgbd_crash_plugin.so" --param crash_at=4 \
  --dataset "$dir/seq" --output "$dir/crash_isolated" > "$dir/crash_isolated.log" 2>&1 || true
failures=$(pair_failures "$dir/crash_isolated")
echo "isolated segfault: $failures"
[[ "$failures" == 4:*"signal 11"* ]] && [ "$(echo "$failures" | wc -l)" -eq 1 ] || fail "isolated segfault"
cat > "$dir/two.yaml" <<YAML
name: two_methods
seed: 1
threads: 1
datasets:
  - path: "$dir/seq"
methods:
  - method: template_centroid_icp
  - {method: plugin, path: "$plugins/librgbd_crash_plugin.so", label: crasher, params: {crash_at: 4}}
YAML
set +e
"$bin" run --quiet "$dir/two.yaml" --output "$dir/crash_inprocess" > "$dir/crash_inprocess.log" 2>&1; rc=$?
set -e
echo "in-process segfault: exit $rc, cells kept: $(ls "$dir/crash_inprocess/cells" | tr '\n' ' ')"
[ "$rc" -ne 0 ] && [ "$(ls "$dir/crash_inprocess/cells" | wc -l)" -eq 1 ] || fail "in-process segfault: the finished cell was not kept"
"$bin" run --quiet --isolate "$dir/two.yaml" --output "$dir/crash_inprocess" > "$dir/resume.log" 2>&1 || true
grep -q "restored" "$dir/resume.log" || { cat "$dir/resume.log"; fail "the finished cell was not restored"; }
rows=$(/usr/bin/python3 -c "import csv,sys; print(sorted(r['method'] for r in csv.DictReader(open(sys.argv[1]))))" "$dir/crash_inprocess/runs.csv")
echo "after the rerun with --isolate: runs.csv rows $rows"
[ "$rows" = "['crasher', 'template_centroid_icp']" ] || fail "runs.csv after the rerun"
echo "PASS"
