#!/usr/bin/env python3
"""Each seed method's end-to-end speed, before and after a change, measured side by side.

Runs every method on one dataset (default: TUM fr1/xyz, every frame, 2 threads) with two builds of
rgbd-bench, the repeats of the two sides interleaved (before, after, then after, before, ...) so that a
drift of the machine falls on both: one experiment (written to OUT/method_speed.yaml), its cells run one at a
time with `run-cell` into OUT/before and OUT/after, then `merge`d, and each side's summary.json written by
the build under test (`rgbd-bench report`). Per method and side it prints the median wall time (total_s:
loading included) with the range over repeats, frames/s, the ratio to the reference method
(open3d_icp_point_to_plane, the speed target's yardstick: each seed method at most 0.9x its time) run by the
same build, each phase (per-frame, per-pair, global), and the stages that take the most time; every median is
the harness's. The trajectories of the two builds must be byte-identical; a difference is printed with its
size.

  scripts/method_speed.py --before ../old-clone/build/rgbd-bench [--after build/rgbd-bench]
                          [--methods m1,m2,...] [--repeats 3] [--threads 2] [--dataset DIR] [--out DIR]

Without --before only the current build is measured; --reuse --out DIR prints the tables of runs made.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
import trajectories  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = "open3d_icp_point_to_plane"
SEEDS = ["sift_fpfh_icp", "micp", "surf_ndt", "sift_projection", "harris_surf_constrained"]


def cpu_name():
    with open("/proc/cpuinfo") as f:
        info = {k.strip(): v for k, v in (line.split(":", 1) for line in f.read().split("\n\n")[0].splitlines() if ":" in line)}
    return f"{info['model name'].strip()} family {info['cpu family'].strip()} model {info['model'].strip()}"


def call(cmd, accepted=(0,)):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode not in accepted:
        sys.exit(f"{' '.join(cmd)} exited {done.returncode}:\n{done.stdout[-2000:]}")
    return done.stdout


def write_experiment(out, methods, args):
    """The measurement as one experiment: every method on the dataset at one thread count, `repeats` times."""
    path = os.path.join(out, "method_speed.yaml")
    text = (f"name: method_speed\nthreads: [{args.threads}]\nrepeats: {args.repeats}\n"
            f"datasets:\n  - path: {json.dumps(args.dataset)}\nmethods:\n" +
            "".join(f"  - method: {json.dumps(m)}\n" for m in methods))
    os.makedirs(out, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def run_cells(sides, experiment, methods, args, out):
    """Each cell (method, repeat) on both builds, the sides' order alternating by repeat; then each side's
    tables, and its summary.json written by the build under test (--after)."""
    cells = json.loads(call([args.after, "plan", experiment, "--json"]))["cells"]
    index = {(c["method"], c["repeat"]): c["index"] for c in cells}
    for r in range(args.repeats):
        order = sides if r % 2 == 0 else sides[::-1]
        for m in methods:
            for side, binary in order:
                # 2: some pairs failed, the cell itself finished
                call([binary, "run-cell", experiment, "--output", os.path.join(out, side), "--quiet",
                      "--cell", str(index[(m, r)])], (0, 2))
    for side, binary in sides:
        call([binary, "merge", experiment, "--output", os.path.join(out, side)], (0, 2))
        call([args.after, "report", os.path.join(out, side), "--no-plots"])


def read_side(out, side):
    """{method: summary.json's cell}, {method: its first repeat's trajectory file}."""
    folder = os.path.join(out, side)
    with open(os.path.join(folder, "summary.json")) as f:
        cells = {c["method"]: c for c in json.load(f)["cells"]}
    paths = {}
    for m, c in cells.items():
        path = os.path.join(folder, "trajectories", f"{m}__{c['dataset']}__t{c['threads']}_r0.txt")
        paths[m] = path if os.path.exists(path) else None
    return cells, paths


def stage_totals(cell, top):
    """The `top` stages with the largest time per run: the median ms per frame or pair times the count."""
    count = {"ms_per_frame.": cell["accuracy"]["frames"], "ms_per_pair.": cell["accuracy"]["pairs"]}
    totals = [(ms * count[key[:key.index(".") + 1]] / 1000.0, key[len("ms_per_"):])
              for key, ms in cell.get("stage_ms", {}).items()]
    return ", ".join(f"{k} {s:.2f} s" for s, k in sorted(totals, reverse=True)[:top])


def trajectory_difference(a, b):
    with open(a) as fa, open(b) as fb:
        ta, tb = fa.read(), fb.read()
    if ta == tb:
        return "identical"
    dt, dr, _ = trajectories.compare(trajectories.read_tum(ta), trajectories.read_tum(tb))
    return f"differs: {dt:.3g} m, {dr:.3g} rad"


def arguments():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before")
    ap.add_argument("--after", default=os.path.join(REPO, "build", "rgbd-bench"))
    ap.add_argument("--methods", default=",".join(SEEDS + [REFERENCE]))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    data = os.environ.get("RGBD_BENCH_DATA", os.path.join(REPO, "..", "shared", "datasets"))
    ap.add_argument("--dataset", default=os.path.join(data, "tum_fr1_xyz"))
    ap.add_argument("--out")
    ap.add_argument("--reuse", action="store_true", help="report the runs already in --out, run nothing")
    args = ap.parse_args()
    sides = [("before", args.before), ("after", args.after)] if args.before else [("after", args.after)]
    if not args.reuse:
        for side, binary in sides:
            if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
                sys.exit(f"--{side} {binary}: not an executable rgbd-bench (build it first)")
        if not os.path.isdir(args.dataset):
            sys.exit(f"--dataset {args.dataset}: no such folder (set RGBD_BENCH_DATA or pass --dataset)")
    elif not args.out or not os.path.isdir(args.out):
        sys.exit("--reuse needs --out DIR, the folder of an earlier run")
    if args.repeats < 1:
        sys.exit("--repeats must be at least 1")
    return args, sides


def main():
    args, sides = arguments()
    methods = args.methods.split(",")
    if REFERENCE not in methods:
        methods.append(REFERENCE)
    out = args.out or tempfile.mkdtemp(prefix="rgbd_method_speed.")
    if not args.reuse:
        run_cells(sides, write_experiment(out, methods, args), methods, args, out)
    cells, paths = {}, {}
    for side, _ in sides:
        cells[side], paths[side] = read_side(out, side)
    print(f"{os.path.basename(args.dataset)}, {args.threads} threads, {args.repeats} repeats interleaved, "
          f"{cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()}; runs under {out}")
    print("median wall time (range over repeats); x ref: the median over the reference method's median, same build")
    print()
    header = ["method"] + [f"{s} {what}" for s, _ in sides for what in ("s", "fps", "x ref")]
    header += ["after / before", "trajectories"] if args.before else []
    total = {s: {m: c["measured"]["total_s"] for m, c in cells[s].items()} for s, _ in sides}
    lines = []
    for m in methods:
        row = [m]
        for s, _ in sides:
            t = total[s][m]
            fps = cells[s][m]["accuracy"]["frames"] / t["median"]
            row += [f"{t['median']:.2f} ({t['min']:.2f}-{t['max']:.2f})", f"{fps:.1f}",
                    f"{t['median'] / total[s][REFERENCE]['median']:.2f}"]
        if args.before:
            same = trajectory_difference(paths["before"][m], paths["after"][m]) \
                if paths["before"].get(m) and paths["after"].get(m) else "none written"
            row += [f"{total['after'][m]['median'] / total['before'][m]['median']:.3f}", same]
        lines.append(row)
    print("\n".join(markdown.table(header, "l" + "r" * (len(header) - 1 - bool(args.before)) + "l" * bool(args.before), lines)))
    print()
    for m in methods:
        for s, _ in sides:
            measured = cells[s][m]["measured"]
            phases = {p: measured[p]["median"] if p in measured else 0.0
                      for p in ("frame_phase_s", "pair_phase_s", "global_phase_s")}
            print(f"{m} {s}: frames {phases['frame_phase_s']:.2f} s, pairs {phases['pair_phase_s']:.2f} s, "
                  f"global {phases['global_phase_s']:.2f} s; stages (summed over threads): "
                  f"{stage_totals(cells[s][m], 4)}")


if __name__ == "__main__":
    main()
