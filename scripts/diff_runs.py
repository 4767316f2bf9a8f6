#!/usr/bin/env python3
"""What a change did to the committed reference runs: every results/*/runs.csv of the working tree against
the same file at a revision, row by row (keyed by method, dataset, threads, repeat), comparing only the
columns the results schema declares the same on any machine (`rgbd-bench schema --json`, its
`deterministic` flag): times and memory are measurements and never repeat. Prints per folder the rows
added and removed and each deterministic column that differs, with an example. scripts/trajectories.py
diff is the pose-by-pose counterpart.

  python3 scripts/diff_runs.py [REV (default HEAD)] [--bench build/rgbd-bench]
"""
import argparse
import csv
import io
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
from schema_columns import is_measured, measured_columns  # noqa: E402


def rows(text):
    return {(r["method"], r["dataset"], r["threads"], r.get("repeat", "0")): r for r in csv.DictReader(io.StringIO(text))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("rev", nargs="?", default="HEAD")
    ap.add_argument("--bench", default=os.path.join(REPO, "build", "rgbd-bench"))
    args = ap.parse_args()
    measured = measured_columns(args.bench, "runs.csv")
    files = subprocess.run(["git", "-C", REPO, "ls-files", "results/*/runs.csv"], capture_output=True, text=True,
                           check=True).stdout.split()
    changed = 0
    for f in files:
        old = subprocess.run(["git", "-C", REPO, "show", f"{args.rev}:{f}"], capture_output=True, text=True)
        if old.returncode != 0:
            print(f"{f}: not at {args.rev}")
            continue
        new = open(os.path.join(REPO, f)).read()
        if old.stdout == new:
            print(f"{f}: byte-identical")
            continue
        o, n = rows(old.stdout), rows(new)
        diffs = {}
        for k in set(o) & set(n):
            for c in set(o[k]) | set(n[k]):
                if not is_measured(c, measured) and o[k].get(c, "") != n[k].get(c, ""):
                    diffs.setdefault(c, []).append((k, o[k].get(c, ""), n[k].get(c, "")))
        changed += bool(diffs or set(o) ^ set(n))
        what = ", ".join(f"{c} ({len(v)} rows, e.g. {v[0][0][0]} @ {v[0][0][1]}: {v[0][1]!r} -> {v[0][2]!r})"
                         for c, v in sorted(diffs.items())) or "none"
        print(f"{f}: {len(o)} -> {len(n)} rows (+{len(set(n) - set(o))} -{len(set(o) - set(n))}); "
              f"deterministic columns that differ: {what}")
    print(f"{changed} of {len(files)} folders differ in rows or deterministic columns")
    return 0


if __name__ == "__main__":
    sys.exit(main())
