#!/usr/bin/env bash
# Resumable experiments: a run killed (SIGKILL) midway, then run again with the same command,
# ends with the same tables as an uninterrupted run: the cells it finished are restored from cells/, the
# rest run. Usage: resume_after_kill.sh RGBD_BENCH SCRATCH_DIR
set -euo pipefail
bin=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cat > "$dir/exp.yaml" <<'YAML'
name: resume_after_kill
seed: 7
threads: 1
repeats: 4
datasets:
  - name: room
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 8, seed: 4}
methods:
  - method: sift_projection
    params: {estimator: rigid, ransac: true}
YAML
"$bin" run "$dir/exp.yaml" --output "$dir/whole" --quiet 2> "$dir/whole.log"

"$bin" run "$dir/exp.yaml" --output "$dir/cut" --quiet 2> "$dir/cut.log" &
pid=$!
while [ "$(ls "$dir/cut/cells" 2>/dev/null | wc -l)" -lt 2 ] && kill -0 "$pid" 2>/dev/null; do sleep 0.1; done
kill -9 "$pid" 2>/dev/null || { echo "FAIL: the run finished before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
done_before=$(ls "$dir/cut/cells" | wc -l)
echo "killed after $done_before of 4 cells"
[ "$done_before" -lt 4 ] || { echo "FAIL: nothing left to resume"; exit 1; }

"$bin" run "$dir/exp.yaml" --output "$dir/cut" --quiet 2> "$dir/resume.log"
restored=$(grep -c "restored" "$dir/resume.log" || true)
echo "restored $restored cell(s)"
[ "$restored" -ge 2 ] || { echo "FAIL: no cell was restored"; cat "$dir/resume.log"; exit 1; }

# Everything but timings and memory must match the uninterrupted run.
/usr/bin/python3 "$(dirname "$0")/compare_tables.py" "$bin" "$dir/whole" "$dir/cut"
diff -r "$dir/whole/trajectories" "$dir/cut/trajectories"
echo "PASS"
