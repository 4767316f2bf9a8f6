#!/usr/bin/env python3
"""A baseline of estimated trajectories, and the pose-by-pose diff of a change against it.

A change that claims to keep what the methods compute (a faster implementation, a refactor of the
results code) proves it here: run the suite at a clean revision before the change, again after it, and
diff. The CI gate's 2% tolerance is not that proof; this diff is, to 1e-9 m and 1e-9 rad by default.

  run     SUITE_OUT                 runs the suite below into SUITE_OUT/<step>/ (build/rgbd-bench)
  collect SUITE_OUT BASELINE        every trajectories/*.txt of SUITE_OUT's folders -> BASELINE/*.txt.gz,
                                    with manifest.json (revision, dirty flag, CPU and SIMD flags per folder)
  diff    A B [--tol-m M --tol-rad R]
                                    A, B: baselines or results folders; per trajectory the largest
                                    translation and rotation difference over the shared stamps; exit 1
                                    when a trajectory is missing on one side, its stamps differ, or a
                                    difference exceeds the tolerance

The suite (about 8 minutes on 2 cores): the main job's synthetic desk walk (every paper method and the
baselines, 1 and 2 threads), the comparison's `reproduce` profile (every method on fr1/xyz every 5th
frame, fr1/desk, Redwood), and paper 001's micp on fr1/xyz, the trajectory found to depend on the CPU.
"""
import argparse
import gzip
import json
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# step name, experiment, extra arguments
SUITE = [
    ("default", "experiments/default.yaml", []),
    ("compare_tum_reproduce", "experiments/compare_tum.yaml", ["--profile", "reproduce"]),
    ("paper001_micp_fr1_xyz", "experiments/paper001_micp.yaml", ["--profile", "fr1_xyz"]),
]


def read_tum(text):
    """{stamp string: (tx, ty, tz, qx, qy, qz, qw)}; the stamp is kept as printed so that stamps compare
    exactly."""
    poses = {}
    for line in text.splitlines():
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        if len(f) != 8:
            raise ValueError(f"not a TUM pose line (8 fields): {line!r}")
        poses[f[0]] = tuple(float(x) for x in f[1:])
    return poses


def rotation_angle(qa, qb):
    """Angle (rad) of the rotation between two unit quaternions (x, y, z, w): 2 acos |<qa, qb>|."""
    dot = abs(sum(a * b for a, b in zip(qa, qb)))
    na = math.sqrt(sum(a * a for a in qa))
    nb = math.sqrt(sum(b * b for b in qb))
    c = min(1.0, dot / (na * nb))
    # 2 acos(c) loses precision near c = 1; the half-angle sine from the quaternion difference does not.
    s = math.sqrt(max(0.0, 1.0 - c * c))
    return 2.0 * math.atan2(s, c)


def compare(a, b):
    """(max translation difference m, max rotation difference rad, problem or None)."""
    if set(a) != set(b):
        only_a, only_b = len(set(a) - set(b)), len(set(b) - set(a))
        return math.inf, math.inf, f"stamps differ ({only_a} only in the first, {only_b} only in the second)"
    dt = dr = 0.0
    for s in a:
        pa, pb = a[s], b[s]
        dt = max(dt, math.dist(pa[:3], pb[:3]))
        dr = max(dr, rotation_angle(pa[3:], pb[3:]))
    return dt, dr, None


def trajectories_of(path):
    """{name: TUM text} of a baseline folder (*.txt.gz) or of a results folder tree (trajectories/*.txt)."""
    out = {}
    for dirpath, _, files in os.walk(path):
        for f in sorted(files):
            full = os.path.join(dirpath, f)
            if f.endswith(".txt.gz"):
                with gzip.open(full, "rt") as h:
                    out[os.path.relpath(full, path)[: -len(".gz")]] = h.read()
            elif f.endswith(".txt") and (os.path.basename(dirpath) == "trajectories" or dirpath == path):
                with open(full) as h:
                    out[os.path.relpath(full, path)] = h.read()
    return out


def cmd_run(args):
    bench = os.path.join(REPO, "build", "rgbd-bench")
    if not os.path.exists(bench):
        sys.exit("build/rgbd-bench: not built (bash scripts/build.sh)")
    status = 0
    for name, exp, extra in SUITE:
        out = os.path.join(args.suite_out, name)
        print(f"{name}: {exp} {' '.join(extra)} -> {out}", flush=True)
        rc = subprocess.call([bench, "run", exp, "--output", out, "--quiet", "--force"] + extra, cwd=REPO)
        if rc not in (0, 2):  # 2: some runs failed; they are results too
            print(f"{name}: exit {rc}", file=sys.stderr)
            status = 1
    return status


def cmd_collect(args):
    os.makedirs(args.baseline, exist_ok=True)
    manifest = {}
    for name in sorted(os.listdir(args.suite_out)):
        folder = os.path.join(args.suite_out, name)
        meta_path = os.path.join(folder, "meta.json")
        if not os.path.exists(meta_path):
            continue
        meta = json.load(open(meta_path))
        keep = ("git", "cpu", "libraries", "compiler", "threads", "seed")
        manifest[name] = {k: meta[k] for k in keep if k in meta}
        for rel, text in trajectories_of(folder).items():
            dest = os.path.join(args.baseline, name, os.path.basename(rel) + ".gz")
            os.makedirs(os.path.dirname(dest), exist_ok=True)
            # mtime=0: the same trajectories give the same bytes, so a re-collected baseline diffs clean in git.
            with open(dest, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as h:
                h.write(text.encode())
    tmp = os.path.join(args.baseline, ".manifest.json.tmp")
    with open(tmp, "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, os.path.join(args.baseline, "manifest.json"))
    print(f"{sum(len(trajectories_of(os.path.join(args.baseline, n))) for n in manifest)} trajectories -> {args.baseline}")
    return 0


def normalise(name):
    """trajectories/<id>.txt and <id>.txt name the same trajectory of one step."""
    parts = name.split(os.sep)
    return os.sep.join(p for p in parts if p != "trajectories")


def cmd_diff(args):
    a = {normalise(k): v for k, v in trajectories_of(args.a).items()}
    b = {normalise(k): v for k, v in trajectories_of(args.b).items()}
    bad = 0
    rows = []
    for name in sorted(set(a) | set(b)):
        if name not in a or name not in b:
            rows.append((name, "missing in " + ("the first" if name not in a else "the second"), None, None))
            bad += 1
            continue
        dt, dr, problem = compare(read_tum(a[name]), read_tum(b[name]))
        over = problem is not None or dt > args.tol_m or dr > args.tol_rad
        bad += over
        rows.append((name, problem or ("DIFFERS" if over else "same"), dt, dr))
    width = max((len(r[0]) for r in rows), default=10)
    for name, what, dt, dr in rows:
        if what == "same" and not args.verbose:
            continue
        figures = "" if dt is None or math.isinf(dt) else f"  max |dt| {dt:.3e} m  max |dR| {dr:.3e} rad"
        print(f"{name:<{width}}  {what}{figures}")
    same = sum(1 for r in rows if r[1] == "same")
    print(f"{same} of {len(rows)} trajectories within {args.tol_m:g} m / {args.tol_rad:g} rad; {bad} not")
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("suite_out")
    c = sub.add_parser("collect")
    c.add_argument("suite_out")
    c.add_argument("baseline")
    d = sub.add_parser("diff")
    d.add_argument("a")
    d.add_argument("b")
    d.add_argument("--tol-m", type=float, default=1e-9)
    d.add_argument("--tol-rad", type=float, default=1e-9)
    d.add_argument("--verbose", action="store_true", help="list the trajectories that agree too")
    args = ap.parse_args()
    return {"run": cmd_run, "collect": cmd_collect, "diff": cmd_diff}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
