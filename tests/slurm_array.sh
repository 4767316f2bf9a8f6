#!/usr/bin/env bash
# Slurm job arrays, against a real Slurm: a single-node cluster on localhost (munged,
# slurmctld, slurmd; config, state, spool, pid and log files in the scratch folder), an experiment
# submitted as an array by `rgbd-bench slurm --submit`, and the merged tables compared with a plain local
# run of the same experiment (timings aside). Then a lost cell: `plan` names it, `merge` reports it, and
# a new `slurm` script asks for that cell alone. Last, a cut-down reproduction step through
# `scripts/reproduce.py --slurm` (its cells as an array, its table script and report as a job after the merge,
# the reproduction report after that), whose merged tables equal a local run's deterministic columns, and a second
# call after a lost cell that submits that cell alone. The daemons this script started are stopped by their pid
# files on exit. Needs root and Debian's slurm-wlm + munge (scripts/setup.sh); elsewhere it says why and
# is skipped (exit 77), except under CI=true, where that is a failure.
# Usage: slurm_array.sh RGBD_BENCH SCRATCH_DIR
set -euo pipefail
bin=$(readlink -f "$1")
dir=$2
started=$(date +%s)

unavailable() {
  echo "slurm test not run: $1"
  if [ "${CI:-}" = "true" ]; then echo "FAIL: CI must run it"; exit 1; fi
  exit 77
}
[ "$(id -u)" -eq 0 ] || unavailable "needs root (slurmd runs jobs as root with SlurmUser=root)"
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || unavailable "$tool not installed (scripts/setup.sh installs slurm-wlm munge)"
done
export PATH="$PATH:/usr/sbin"

rm -rf "$dir"
mkdir -p "$dir/slurm/state" "$dir/slurm/spool" "$dir/slurm/log"
pids=()
cleanup() {
  for f in "$dir/slurm/slurmd.pid" "$dir/slurm/slurmctld.pid" "${munge_pid_file:-}"; do
    [ -n "$f" ] && [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
}
trap cleanup EXIT

# munge: reuse a running daemon, else start one (its pid file then tells cleanup what to stop).
if ! pgrep -x munged >/dev/null; then
  mkdir -p /run/munge "$dir/munge"
  [ -f /etc/munge/munge.key ] || unavailable "no /etc/munge/munge.key (reinstall munge)"
  munge_pid_file="$dir/munge/munged.pid"
  munged --force --pid-file="$munge_pid_file" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    || unavailable "munged did not start: $(tail -3 "$dir/munge/munged.log" 2>/dev/null)"
fi

host=$(hostname -s)
conf="$dir/slurm/slurm.conf"
cat > "$conf" <<CONF
ClusterName=rgbdci
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$dir/slurm/state
SlurmdSpoolDir=$dir/slurm/spool
SlurmctldPidFile=$dir/slurm/slurmctld.pid
SlurmdPidFile=$dir/slurm/slurmd.pid
SlurmctldLogFile=$dir/slurm/log/slurmctld.log
SlurmdLogFile=$dir/slurm/log/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -f "$conf" || unavailable "slurmctld did not start: $(tail -5 "$dir/slurm/log/slurmctld.log")"
slurmd -f "$conf" || unavailable "slurmd did not start: $(tail -5 "$dir/slurm/log/slurmd.log")"
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null | head -1 || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { echo "FAIL: the node never became idle (state '$state')"; tail -20 "$dir/slurm/log/"*.log; exit 1; }
echo "cluster up after $(( $(date +%s) - started )) s: node $host, $(nproc) CPUs"

# Two thread counts, so the array asks for whole nodes; 2 repeats: 4 cells.
cat > "$dir/exp.yaml" <<'YAML'
name: slurm_array
seed: 3
threads: [1, 2]
repeats: 2
datasets:
  - name: room
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 10, seed: 8}
methods:
  - method: sift_projection
    params: {estimator: rigid, ransac: true}
YAML
"$bin" run "$dir/exp.yaml" --output "$dir/local" --quiet 2> "$dir/local.log"

"$bin" slurm "$dir/exp.yaml" --output "$dir/cluster" --submit | tee "$dir/submit.log"
grep -q -- "--exclusive" "$dir/cluster/slurm/cells.sbatch" || { echo "FAIL: a speedup grid without --exclusive"; exit 1; }
grep -q -- "--array=0,1,2,3" "$dir/cluster/slurm/cells.sbatch" || { echo "FAIL: expected an array of the 4 cells"; cat "$dir/cluster/slurm/cells.sbatch"; exit 1; }
merge_job=$(sed -n 's/.*merge \([0-9][0-9]*\).*/\1/p' "$dir/submit.log")
[ -n "$merge_job" ] || { echo "FAIL: no merge job id"; exit 1; }
for _ in $(seq 600); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h)" ] || { echo "FAIL: jobs still queued after 300 s"; squeue; exit 1; }
grep -q "4 finished, 0 failed, 0 missing" "$dir/cluster/slurm/logs/merge.log" \
  || { echo "FAIL: merge job"; cat "$dir/cluster/slurm/logs/"*.log; exit 1; }
grep -q "Cells ran on \`$host\` (4)" "$dir/cluster/report.md" || { echo "FAIL: report names no nodes"; exit 1; }
echo "array of 4 cells and merge done after $(( $(date +%s) - started )) s"

/usr/bin/python3 "$(dirname "$0")/compare_tables.py" "$bin" "$dir/local" "$dir/cluster"
diff -r "$dir/local/trajectories" "$dir/cluster/trajectories"

# A lost cell (a node died): plan and merge name it, and a resubmission asks for it alone.
rm "$dir/cluster/cells/sift_projection__room__t2_r1.json"
"$bin" plan "$dir/exp.yaml" --output "$dir/cluster" | tee "$dir/plan.log"
grep -qP "^3\tsift_projection__room__t2_r1\tmissing$" "$dir/plan.log" || { echo "FAIL: plan"; exit 1; }
if "$bin" merge "$dir/exp.yaml" --output "$dir/cluster" > "$dir/merge2.log"; then echo "FAIL: merge with a missing cell exited 0"; exit 1; fi
grep -qP "^missing: 3\tsift_projection__room__t2_r1$" "$dir/merge2.log" || { echo "FAIL: merge did not name the missing cell"; exit 1; }
"$bin" slurm "$dir/exp.yaml" --output "$dir/cluster" > /dev/null
grep -q -- "--array=3$" "$dir/cluster/slurm/cells.sbatch" || { echo "FAIL: resubmission should ask for cell 3 alone"; exit 1; }
echo "lost cell resubmitted alone after $(( $(date +%s) - started )) s"

# reproduce.py --slurm on paper 004's sequences at their quick profile (4 cells), against the same step run here.
repo=$(cd "$(dirname "$0")/.." && pwd)
step=paper004_sequences
wait_for_queue() {
  for _ in $(seq 600); do
    [ -z "$(squeue -h 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  echo "FAIL: jobs still queued after 300 s"; squeue; exit 1
}
/usr/bin/python3 "$repo/scripts/reproduce.py" --quick --only $step --root "$dir/repro_local" --bench "$bin" > "$dir/repro_local.log" 2>&1 \
  || { echo "FAIL: local reproduction step"; cat "$dir/repro_local.log"; exit 1; }
/usr/bin/python3 "$repo/scripts/reproduce.py" --quick --only $step --root "$dir/repro_slurm" --bench "$bin" --slurm \
  > "$dir/repro_slurm.log" 2>&1 || { echo "FAIL: reproduce.py --slurm"; cat "$dir/repro_slurm.log"; exit 1; }
grep -q "$step: submitted, tables job" "$dir/repro_slurm.log" || { echo "FAIL: no tables job"; cat "$dir/repro_slurm.log"; exit 1; }
wait_for_queue
cluster_step="$dir/repro_slurm/$step"
[ -f "$cluster_step/slurm/tables.done" ] || { echo "FAIL: the tables job did not finish"; cat "$cluster_step/slurm/logs/"*.log; exit 1; }
[ -s "$dir/repro_slurm/REPRODUCTION.md" ] || { echo "FAIL: no reproduction report"; cat "$dir/repro_slurm/reproduce_report.log"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/compare_tables.py" "$bin" "$dir/repro_local/$step" "$cluster_step"
diff "$dir/repro_local/$step/cloud_error.csv" "$cluster_step/cloud_error.csv" \
  || { echo "FAIL: the table script's output differs"; exit 1; }
# Nothing missing: nothing submitted. A lost cell: that cell alone.
/usr/bin/python3 "$repo/scripts/reproduce.py" --quick --only $step --root "$dir/repro_slurm" --bench "$bin" --slurm > "$dir/repro_again.log" 2>&1
grep -q "$step: nothing submitted" "$dir/repro_again.log" || { echo "FAIL: a finished step was submitted again"; cat "$dir/repro_again.log"; exit 1; }
lost=$(ls "$cluster_step/cells/"*.json | sort | sed -n 2p)
rm "$lost"
/usr/bin/python3 "$repo/scripts/reproduce.py" --quick --only $step --root "$dir/repro_slurm" --bench "$bin" --slurm > "$dir/repro_lost.log" 2>&1
grep -qP -- "^#SBATCH --array=\d+$" "$cluster_step/slurm/cells.sbatch" \
  || { echo "FAIL: the lost cell was not submitted alone"; cat "$cluster_step/slurm/cells.sbatch"; exit 1; }
wait_for_queue
[ -f "$lost" ] || { echo "FAIL: the lost cell was not run again"; exit 1; }
echo "reproduce.py --slurm step and its resubmission done after $(( $(date +%s) - started )) s"
echo "Slurm test wall time: $(( $(date +%s) - started )) s"
echo "PASS"
