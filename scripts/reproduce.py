#!/usr/bin/env python3
"""One command for every paper table and the method comparison.

Runs the paper experiments and the comparison from the committed configs (experiments/*.yaml) with
build/rgbd-bench, their table scripts and `rgbd-bench report` (plots), then writes the reproduction report:
per paper what it claims, its published table, ours from the same protocol, the plots, and where and why
the numbers differ. Every number in the report is read from a results file; the prose carries none.

  full:    results/<experiment>/ (the committed reference runs, overwritten) and paper/REPRODUCTION.md, with
           paper/REPRODUCTION.html beside it (the same text as a page: sortable tables, no network);
           about 2 hours on 2 vCPUs (results/reproduce_times.csv has each step's)
  --quick: each experiment's `quick` profile into results/quick/<experiment>/ and
           results/quick/REPRODUCTION.md; a few minutes

A step whose results are still what the code gives is reused, not run again (reusable()): its folder
was made at a clean revision, no commit since touches the sources that step depends on
(reproduction_report.sources_of: the harness layers, the blocks and the methods it runs), its config.yaml
is the experiment file as it is now, its command line is the one this run would use, and it finished.
Its Python table scripts still run (they are not sources); its report.md and plots stay as made. --force
runs every step.

--jobs N runs up to N steps side by side, but only steps whose every cell runs on one thread (the
experiment's `threads`, or its profile's, is 1: they measure no speedup and each keeps one core busy), and
only with each other, before the rest; every other step still has the machine to itself. The per-run times
such a step records are then taken beside another step (no claim or table reads them). Default 1. A step that
has the machine to itself runs its one-thread analyses (SIDE_BY_SIDE: `localise`) side by side, one per core.

Step wall times go to <root>/reproduce_times.csv (a reused step keeps the time it took when made); the
total there is their sum, and the run prints its elapsed time beside it. Beside each wall time: the seconds its
cells took (runs.csv's total_s, or pairwise.csv's ms) and the rest, the time outside cells (rendering, the
analyses, the tables, the report), and the share of the whole the rest is. A failing step is reported and the
others still run; the exit status is 1 if any step failed.

--slurm [--partition P] submits each `run` step's cells as a job array (`rgbd-bench slurm --submit`: the cells,
then the merge), its table scripts and report as a job depending on the merge, and the reproduction report as a
job depending on every step; the steps `slurm` cannot run (the pairwise ones) run here, in order, first. Called
again after a lost node, it submits only what is missing: a step whose cells all finished and whose tables job
completed (slurm/tables.done) is left alone, and `rgbd-bench slurm` puts only the missing cells in an array.
usage: /usr/bin/python3 scripts/reproduce.py [--quick] [--only NAME[,NAME]] [--jobs N] [--force] [--dry-run] [--report-only] [--bench PATH]
       [--slurm [--partition P]]
"""
import argparse
import csv
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
from atomic import write_atomic  # noqa: E402
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

# claims_paper001's robot sequences (experiments/claims_paper001.yaml), each localised for Tables I/II: every
# seed in a full run, its quick profile's one seed with --quick.


def localise_robot_sequences(quick):
    seeds = [105] if quick else range(105, 115)
    return [["{bench}", "localise", "{out}", "--dataset", d, "--output", "{out}/localisation_%s.md" % d,
             "--csv", "{out}/localisation_%s.csv" % d]
            for d in (f"robot_{light}_s{seed}" for light in ("standard", "low") for seed in seeds)]


# The per-pair and per-frame tables the claims engine reads (`rgbd-bench claims`, docs/claims.md), kept
# gzipped beside the folder's other committed files, so that every decision and finding can be recomputed
# from the repository: the claims' folders and the protocol runs their findings measure.
GZIPPED = ("pairs.csv", "frames.csv", "pairwise.csv")

# The analyses whose exit 2 means "ran; some items failed, and the results say which": a mesh that failed,
# a sequence of which no frame recognised three landmarks (localise), a map room-width could not measure.
# The step goes on.
PARTIAL_OK = ("mesh", "localise", "room-width")

# name, experiment, kind ("run" or "pairwise"), commands after it ({out}: results folder, {bench}: binary),
# full-run profile (None: the whole experiment). --quick always uses the experiment's `quick` profile.
STEPS = [
    ("paper000_table1", "run", [[PY, "scripts/paper000_table1.py", "{out}"]], None),
    ("paper000_fig4", "run", [], None),
    ("paper001_micp", "run", [["{bench}", "localise", "{out}", "--dataset", f"robot_{light}_light", "--places", "3",
                               "--output", f"{{out}}/localisation_{light}_light.md",
                               "--summary", f"{{out}}/localisation_{light}_light_summary.csv"] for light in ("standard", "low")] +
                             [["{bench}", "mesh", "{out}", "--no-preview"]], None),
    ("paper002_table1", "run", [["{bench}", "room-width", "{out}"]], None),
    ("paper003_ndt_init", "run", [[PY, "scripts/paper003_ndt_init.py", "{out}"], ["{bench}", "time-offset", "{out}"]], None),
    ("paper003_sequences", "run", [], None),
    ("paper004_outliers", "pairwise", [[PY, "scripts/paper004_outliers.py", "{out}"]], None),
    ("paper004_sequences", "run", [["{bench}", "cloud-error", "{out}"]], None),
    ("compare_tum", "run", [["{bench}", "time-offset", "{out}"]], "reproduce"),
    # The test-split runs that decide the claims of paper/claims/*.yaml (`rgbd-bench claims`).
    ("claims_paper000_speedup", "run", [], None),
    ("claims_paper000_fig4", "run", [], None),
    ("claims_paper001", "run", localise_robot_sequences, None),
    ("claims_paper002", "run", [["{bench}", "room-width", "{out}"]], None),
    ("claims_paper003", "run", [], None),
    ("claims_paper004_outliers", "pairwise", [], None),
    ("claims_paper004_sequences", "run", [["{bench}", "cloud-error", "{out}"]], None),
]


def output_dir(root, name, profile):
    return os.path.join(root, name if profile != "reproduce" else name + "_reproduce")


def first_command(step, root, bench, quick):
    """(results folder, the experiment's command line)."""
    name, kind, _, full_profile = step
    profile = "quick" if quick else full_profile
    out = output_dir(root, name, profile)
    first = [bench, kind, f"experiments/{name}.yaml", "--output", out] + (["--quiet", "--force"] if kind == "run" else [])
    first += ["--profile", profile] if profile else []
    return out, first


def plan(bench, name, profile=None):
    """The experiment's expansion as the harness reads it (`rgbd-bench plan --json`): threads, datasets with
    their splits, methods, cells. The experiment file itself is the harness's to read."""
    command = [os.path.join(REPO, bench), "plan", os.path.join("experiments", name + ".yaml"), "--json"]
    done = subprocess.run(command + (["--profile", profile] if profile else []), cwd=REPO, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)}: {done.stderr.strip() or 'exit %d' % done.returncode}")
    return json.loads(done.stdout)


def one_thread(step, quick, bench):
    """Whether every cell of a `run` step runs on one thread: the thread counts its plan gives (its profile's
    where that sets them) are [1]. Such steps may share the machine with each other."""
    name, kind, _, full_profile = step
    if kind != "run":
        return False
    return plan(bench, name, "quick" if quick else full_profile)["threads"] == [1]


def reusable(step, root, bench, quick, times, repo=REPO):
    """None when the step must run; otherwise why its results folder stands (see the module's help). An
    uncommitted change under the step's sources also makes it run (the binary may not be the revision's)."""
    import reproduction_report as rr
    name = step[0]
    out, first = first_command(step, root, bench, quick)
    m = rr.meta(os.path.join(repo, out))
    git = m.get("git", {})
    if not git.get("revision") or git.get("dirty") or m.get("command_line") != " ".join(first):
        return None
    if times.get(name, {}).get("ok") != "1":
        return None
    try:
        with open(os.path.join(repo, out, "config.yaml")) as a, open(os.path.join(repo, "experiments", name + ".yaml")) as b:
            if a.read() != b.read():
                return None
    except OSError:
        return None
    sources = rr.sources_of(name)
    if rr.currency(repo, git["revision"], False, sources) != "current":
        return None
    changed = subprocess.run(["git", "-C", repo, "status", "--porcelain", "--", *sources], capture_output=True, text=True)
    if changed.returncode != 0 or changed.stdout.strip():
        return None
    return f"reused: made at {git['revision'][:12]}, no commit since under its sources"


def gzip_tables(out):
    """out/<table>.gz for each GZIPPED table there, byte-identical for identical tables (no name, mtime 0)."""
    import gzip
    for name in GZIPPED:
        path = os.path.join(REPO, out, name)
        if not os.path.exists(path):
            continue
        with open(path, "rb") as src:
            data = gzip.compress(src.read(), mtime=0)
        write_atomic(path + ".gz", data)


# The analyses that run on one thread and write only the files their command line names: consecutive ones in a
# step run side by side, one per core, where the step has the machine to itself (claims_paper001's localisations).
SIDE_BY_SIDE = ("localise",)


def run_commands(commands, log, width, side_by_side=SIDE_BY_SIDE):
    """Runs (command, accepted exit codes) in order; a run of consecutive side_by_side ones (by their first argument)
    goes to a pool of `width` workers, each command into a log of its own, appended in order. Returns the first
    (command, exit code) not accepted, or None."""
    def call(c, f):
        f.write("$ " + " ".join(c) + "\n")
        f.flush()
        return subprocess.call(c, cwd=REPO, stdout=f, stderr=subprocess.STDOUT)

    i = 0
    while i < len(commands):
        j = i + 1
        while width > 1 and commands[i][0][1] in side_by_side and j < len(commands) and commands[j][0][1] in side_by_side:
            j += 1
        batch = commands[i:j]
        if len(batch) == 1:
            codes = [call(batch[0][0], log)]
        else:
            logs = [tempfile.TemporaryFile("w+") for _ in batch]
            with ThreadPoolExecutor(max_workers=width) as pool:
                codes = list(pool.map(call, [c for c, _ in batch], logs))
            for f in logs:
                f.seek(0)
                log.write(f.read())
                f.close()
        for (c, accepted), rc in zip(batch, codes):
            if rc not in accepted:
                return c, rc
        i = j
    return None


def run_step(step, root, bench, quick, log, reuse_reason=None, width=1):
    """Runs one experiment and what follows it (with reuse_reason: only its Python scripts), SIDE_BY_SIDE
    analyses up to `width` at a time; returns (results folder, seconds, ok)."""
    name, _, post, _ = step
    post = post(quick) if callable(post) else post
    out, first = first_command(step, root, bench, quick)
    if reuse_reason:
        log.write(f"step {name}: {reuse_reason}\n")
        post = [c for c in post if c[0] == PY]
    # Exit 2 of run / pairwise / PARTIAL_OK: some runs or items failed; they are in the results, the step goes on.
    commands = [] if reuse_reason else [(first, (0, 2))]
    commands += [(c, (0, 2) if c[1] in PARTIAL_OK else (0,)) for c in post]
    if not reuse_reason:
        commands.append(([bench, "report", out], (0,)))
    start = time.monotonic()
    failed = run_commands([([a.format(out=out, bench=bench) for a in c], ok) for c, ok in commands], log, width)
    if failed:
        log.write(f"step {name}: exit {failed[1]} from {failed[0][1]}\n")
        return out, time.monotonic() - start, False
    if not reuse_reason and name.startswith(("claims_", "paper")):
        gzip_tables(out)
    return out, time.monotonic() - start, True


def html_page(bench, report):
    """The report as a page beside it (REPRODUCTION.html: `rgbd-bench report FILE.md`, the review pages'
    renderer and style, sortable tables, no network); None, with the reason printed, where it cannot be made."""
    if not os.path.exists(os.path.join(REPO, bench)):
        print(f"{bench}: not built, so no HTML page beside {report}")
        return None
    made = subprocess.run([bench, "report", report], cwd=REPO, capture_output=True, text=True)
    if made.returncode != 0:
        print(f"no HTML page beside {report}: {(made.stderr or made.stdout).strip()}")
        return None
    return os.path.splitext(report)[0] + ".html"


def cells_seconds(out):
    """Seconds the step's cells took: runs.csv's total_s summed (pairwise.csv's per-task ms for a pairwise step);
    None without either file."""
    runs, pairwise = os.path.join(REPO, out, "runs.csv"), os.path.join(REPO, out, "pairwise.csv")
    if os.path.exists(runs):
        with open(runs) as f:
            return sum(float(r["total_s"]) for r in csv.DictReader(f) if r.get("total_s") not in (None, ""))
    if os.path.exists(pairwise):
        with open(pairwise) as f:
            return sum(float(r["ms"]) for r in csv.DictReader(f) if r.get("ms") not in (None, "")) / 1000.0
    return None


def outside_cells(times, steps):
    """Per step (wall s, cells s, outside s) from reproduce_times.csv's rows, and the totals' line."""
    lines, wall, cells = [], 0.0, 0.0
    for name in steps:
        r = times.get(name)
        if not r or r.get("cells_s") in (None, ""):
            continue
        w, c = float(r["wall_s"]), float(r["cells_s"])
        wall, cells = wall + w, cells + c
        lines.append(f"    {name}: {w:.0f} s, cells {c:.0f} s, outside cells {w - c:.0f} s")
    if wall > 0:
        lines.append(f"  time outside cells: {wall - cells:.0f} s of {wall:.0f} s ({100 * (wall - cells) / wall:.1f}%)")
    return lines


def slurm_step(step, root, bench, quick, partition, log):
    """Submits one `run` step: its cells and merge (rgbd-bench slurm), then its table scripts and report as a job
    after the merge; returns that job's id, or None when nothing was missing (or the submission failed: logged)."""
    name, _, post, _ = step
    post = post(quick) if callable(post) else post
    out, first = first_command(step, root, bench, quick)
    done = os.path.join(REPO, out, "slurm", "tables.done")
    plan_cmd = [bench, "plan"] + first[2:3] + ["--output", out] + [a for a in first[5:] if a not in ("--quiet", "--force")]
    plan = subprocess.run(plan_cmd, cwd=REPO, capture_output=True, text=True)
    states = [line.split("\t")[-1] for line in plan.stdout.splitlines() if line.strip()]
    if os.path.exists(done) and plan.returncode == 0 and states and all(s == "finished" for s in states):
        log.write(f"step {name}: every cell finished and its tables made on the cluster; nothing submitted\n")
        return None
    submit = [bench, "slurm"] + first[2:3] + ["--output", out, "--submit"] + (["--partition", partition] if partition else [])
    submit += [a for a in first[5:] if a not in ("--quiet", "--force")]
    log.write("$ " + " ".join(submit) + "\n")
    log.flush()
    r = subprocess.run(submit, cwd=REPO, capture_output=True, text=True)
    log.write(r.stdout + r.stderr)
    merge = re.findall(r"merge (\d+)", r.stdout)
    if r.returncode != 0 or not merge:
        log.write(f"step {name}: rgbd-bench slurm failed (exit {r.returncode})\n")
        return None
    if os.path.exists(done):
        os.remove(done)
    commands = [[a.format(out=out, bench=bench) for a in c] for c in post] + [[bench, "report", out]]
    gzip = [PY, "-c", f"import sys; sys.path.insert(0, 'scripts'); import reproduce; reproduce.gzip_tables({out!r})"]
    # As run_step: exit 2 of mesh (some meshes failed, listed in the results) lets the step go on.
    script = " && ".join(("({} || [ $? -eq 2 ])" if c[1] in PARTIAL_OK else "{}").format(" ".join(shlex.quote(a) for a in c))
                         for c in commands + ([gzip] if name.startswith(("claims_", "paper")) else []))
    script += " && touch " + shlex.quote(done)
    return sbatch(["--dependency=afterany:" + merge[-1], "--job-name=rgbd-" + name + "-tables",
                   "--output=" + os.path.join(REPO, out, "slurm", "logs", "tables.log")], script, partition, log)


def sbatch(options, script, partition, log):
    """sbatch --parsable --wrap SCRIPT (run in the repository); the job id, or None (logged)."""
    cmd = ["sbatch", "--parsable", "--chdir=" + REPO] + (["--partition=" + partition] if partition else []) + options
    cmd += ["--wrap", script]
    log.write("$ " + " ".join(shlex.quote(a) for a in cmd) + "\n")
    r = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    log.write(r.stdout + r.stderr)
    return r.stdout.strip().split(";")[0] if r.returncode == 0 and r.stdout.strip() else None


def reproduce_on_slurm(steps, args, root, report, times, log):
    """--slurm: the pairwise steps here, in order; every `run` step on the cluster; the report after them all.
    Returns the names of the steps that failed."""
    failed, jobs = [], []
    local = [s for s in steps if s[1] != "run"]
    if local:
        print("run here (rgbd-bench slurm runs `run` experiments only): " + ", ".join(s[0] for s in local), flush=True)
    for step in local:
        reason = None if args.force else reusable(step, root, args.bench, args.quick, times)
        out, seconds, ok = run_step(step, root, args.bench, args.quick, log, reason)
        print(f"    {step[0]}: {'reused' if reason else f'{seconds:.0f} s'}{'' if ok else ' FAILED'}", flush=True)
        if not ok:
            failed.append(step[0])
    for step in (s for s in steps if s[1] == "run"):
        reason = None if args.force else reusable(step, root, args.bench, args.quick, times)
        if reason:
            print(f"    {step[0]}: {reason}", flush=True)
            continue
        job = slurm_step(step, root, args.bench, args.quick, args.partition, log)
        print(f"    {step[0]}: " + (f"submitted, tables job {job}" if job else "nothing submitted (see the log)"), flush=True)
        if job:
            jobs.append(job)
    if jobs:
        rerun = [PY, os.path.join(REPO, "scripts", "reproduce.py"), "--report-only", "--root", root, "--output", report,
                 "--bench", args.bench]
        rerun += ["--quick"] if args.quick else []
        job = sbatch(["--dependency=afterany:" + ":".join(jobs), "--job-name=rgbd-reproduction-report",
                      "--output=" + os.path.join(REPO, root, "reproduce_report.log")],
                     " ".join(shlex.quote(a) for a in rerun), args.partition, log)
        print(f"submitted the reproduction report as job {job}, after {len(jobs)} step job(s)", flush=True)
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="each experiment's quick profile, into results/quick/")
    ap.add_argument("--only", default="", help="comma-separated experiment names (default: all)")
    ap.add_argument("--report-only", action="store_true", help="rewrite the report from existing results")
    ap.add_argument("--force", action="store_true", help="run every step, also those whose results are current")
    ap.add_argument("--jobs", type=int, default=1, help="run up to N one-thread steps side by side (the others alone)")
    ap.add_argument("--dry-run", action="store_true", help="say which steps would run (with their last wall time) and which are reused")
    # Relative to the repository (the steps run there), so meta.json's command line names no machine's path.
    ap.add_argument("--bench", default=os.path.join("build", "rgbd-bench"))
    ap.add_argument("--root", help="results root (default: results/, or results/quick/ with --quick)")
    ap.add_argument("--output", help="the report (default: paper/REPRODUCTION.md for results/, else ROOT/REPRODUCTION.md)")
    ap.add_argument("--slurm", action="store_true", help="submit each run step's cells as a Slurm job array (rgbd-bench slurm)")
    ap.add_argument("--partition", default="", help="Slurm partition for --slurm (default: the cluster's)")
    args = ap.parse_args()
    root = args.root or (os.path.join("results", "quick") if args.quick else "results")
    # The committed report is the committed reference runs' alone: a run into any other root reports beside it.
    report = args.output or (os.path.join("paper", "REPRODUCTION.md") if root == "results" and not args.quick
                             else os.path.join(root, "REPRODUCTION.md"))
    if args.jobs < 1:
        sys.exit(f"--jobs {args.jobs}: at least 1 (1 runs every step alone)")
    only = set(filter(None, args.only.split(",")))
    unknown = only - {s[0] for s in STEPS}
    if unknown:
        sys.exit(f"--only: no step named {', '.join(sorted(unknown))}; steps: {', '.join(s[0] for s in STEPS)}")
    steps = [s for s in STEPS if not only or s[0] in only]
    if not args.report_only and not os.path.exists(os.path.join(REPO, args.bench)):
        sys.exit(f"{args.bench}: not built (cmake --build build)")
    os.makedirs(os.path.join(REPO, root), exist_ok=True)
    times_path = os.path.join(REPO, root, "reproduce_times.csv")
    times = {r["step"]: r for r in csv.DictReader(open(times_path))} if os.path.exists(times_path) else {}
    if args.dry_run:
        due = 0.0
        for step in steps:
            reason = None if args.force else reusable(step, root, args.bench, args.quick, times)
            last = float(times.get(step[0], {}).get("wall_s", "nan"))
            due += 0 if reason else last
            print(f"{step[0]}: {reason or f'runs (last time {last:.0f} s)'}")
        print(f"steps to run: {due:.0f} s by their last wall times")
        return 0
    failed = []
    if args.slurm and not args.report_only:
        with open(os.path.join(REPO, root, "reproduce.log"), "a") as log:
            failed = reproduce_on_slurm(steps, args, root, report, times, log)
        print("the report is written by its job when the steps' jobs end" + (f"; failed here: {', '.join(failed)}" if failed else ""))
        return 1 if failed else 0
    if not args.report_only:
        started = time.monotonic()
        with open(os.path.join(REPO, root, "reproduce.log"), "a") as log:
            def record(step, reason, out, seconds, ok):
                if reason and ok:
                    print(f"    {step[0]}: {reason} ({seconds:.0f} s for its scripts)", flush=True)
                    return
                cells = cells_seconds(out) if ok else None
                times[step[0]] = {"step": step[0], "results": out, "wall_s": f"{seconds:.1f}",
                                  "cells_s": "" if cells is None else f"{cells:.1f}", "ok": "1" if ok else "0"}
                print(f"    {step[0]}: {seconds:.0f} s{'' if ok else ' FAILED (see ' + root + '/reproduce.log)'}", flush=True)
                if not ok:
                    failed.append(step[0])

            def run(step, step_log):
                print(f"[{time.strftime('%H:%M:%S')}] {step[0]} ...", flush=True)
                reason = None if args.force else reusable(step, root, args.bench, args.quick, times)
                # A step beside another runs its analyses one at a time; a step alone, one per core.
                width = 1 if step in shared else (os.cpu_count() or 1)
                return (reason,) + run_step(step, root, args.bench, args.quick, step_log, reason, width)

            shared = [s for s in steps if args.jobs > 1 and one_thread(s, args.quick, args.bench)]
            # Side by side, each into a log of its own (the commands write to it directly), appended in step order.
            logs = {s[0]: tempfile.TemporaryFile("w+") for s in shared}
            with ThreadPoolExecutor(max_workers=args.jobs) as pool:
                results = list(pool.map(lambda s: run(s, logs[s[0]]), shared))
            for step, result in zip(shared, results):
                logs[step[0]].seek(0)
                log.write(logs[step[0]].read())
                logs[step[0]].close()
                record(step, *result)
            for step in (s for s in steps if s not in shared):
                record(step, *run(step, log))
        print(f"elapsed {time.monotonic() - started:.0f} s" + (f" ({len(shared)} one-thread steps side by side)" if shared else ""))
        print("\n".join(outside_cells(times, [s[0] for s in steps])))
        # The total is the sum of every step's latest wall time, so that a run of some steps (--only)
        # leaves it true for the results it describes.
        listed = [times[k] for k in [s[0] for s in STEPS] if k in times]
        cells_known = [float(r["cells_s"]) for r in listed if r.get("cells_s") not in (None, "")]
        times["total"] = {"step": "total", "results": root, "wall_s": f"{sum(float(r['wall_s']) for r in listed):.1f}",
                          "cells_s": f"{sum(cells_known):.1f}" if len(cells_known) == len(listed) else "",
                          "ok": "1" if all(r["ok"] == "1" for r in listed) else "0"}
        rows = [times[k] for k in [s[0] for s in STEPS] + ["total"] if k in times]
        write_atomic(times_path, "step,results,wall_s,cells_s,ok\n" +
                     "".join(f"{r['step']},{r['results']},{r['wall_s']},{r.get('cells_s', '')},{r['ok']}\n" for r in rows))
    import reproduction_report  # noqa: E402

    os.chdir(REPO)
    # The registered claims decided on the test-split folders, and measured on the protocol runs (shown).
    claims = [args.bench, "claims", root] + (["--cut-down"] if args.quick else [])
    if subprocess.call(claims, cwd=REPO) != 0:
        failed.append("claims")
    text = reproduction_report.build(root, quick=args.quick, report_path=report)
    write_atomic(os.path.join(REPO, report), text)
    page = html_page(args.bench, report)
    print(f"wrote {report}" + (f" and {page}" if page else "") +
          (f"; failed steps: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
