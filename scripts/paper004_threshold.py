#!/usr/bin/env python3
"""Paper 004's estimator threshold T from the tune-split sweep experiments/tuning/paper004_threshold.yaml.

Per variant and T (pairwise.csv's sweep columns: sweep_of names the variant, sweep_value is T, the
swept inlier_threshold_m): outliers left among the kept correspondences, the outlier rate, pairs estimated
and within the thresholds. The declared rule: the largest T, up to the outlier distance (the experiment's
success.outlier_cm of the folder's config.yaml, as `rgbd-bench plan --json` reads it) that defines an
outlier, at which the variant constrained_ransac (constrained matching + RANSAC) keeps at most 1% outliers. Refuses rows off the tune
split (pairwise.csv `split`) and a folder written before the sweep columns existed.
Writes RESULTS/threshold.md.
usage: /usr/bin/python3 scripts/paper004_threshold.py results/tuning/paper004_threshold
"""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

MAX_RATE = 0.01
RULED = "constrained_ransac"  # the variant the rule chooses T for (experiments/tuning/paper004_threshold.yaml)
THRESHOLD = "inlier_threshold_m"


def main(results):
    rows = [r for r in csv.DictReader(open(os.path.join(results, "pairwise.csv"))) if r.get("magnitude")]
    off = sorted({(r["dataset"], r.get("split", "")) for r in rows if r.get("split") != "tune"})
    if off:
        for d, s in off:
            print(f"refused: {d} is on split '{s or 'unlisted'}', not the tune split", file=sys.stderr)
        return 1
    if not any(r.get("sweep_parameter") for r in rows):
        print(f"{results}: pairwise.csv has no sweep columns (written before experiments could declare a sweep): "
              "re-run experiments/tuning/paper004_threshold.yaml", file=sys.stderr)
        return 1
    # The folder's experiment as the harness reads it (`rgbd-bench plan --json`), not its YAML.
    bench = os.environ.get("RGBD_BENCH") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build",
                                                         "rgbd-bench")
    plan = subprocess.run([bench, "plan", os.path.join(results, "config.yaml"), "--json"], capture_output=True, text=True)
    if plan.returncode != 0:
        print(f"{results}/config.yaml: no readable success.outlier_cm, which defines an outlier "
              f"({plan.stderr.strip() or bench + ' exited ' + str(plan.returncode)})", file=sys.stderr)
        return 1
    outlier_m = json.loads(plan.stdout)["success"]["outlier_cm"] / 100  # a T above it would call outliers inliers
    table = []
    for label in dict.fromkeys(r["method"] for r in rows if r.get("sweep_parameter") == THRESHOLD):
        mine = [r for r in rows if r["method"] == label]
        outliers = sum(int(r["gt_outliers"]) for r in mine if r.get("gt_outliers"))
        kept = sum(int(r["kept"]) for r in mine if r.get("kept"))
        table.append({"variant": mine[0]["sweep_of"], "T": float(mine[0]["sweep_value"]), "outliers": outliers,
                      "kept": kept, "rate": outliers / kept if kept else float("nan"),
                      "ok": sum(r["ok"] == "1" for r in mine), "success": sum(r["success"] == "1" for r in mine),
                      "pairs": len(mine)})
    table.sort(key=lambda t: (t["variant"], t["T"]))
    eligible = [t for t in table if t["variant"] == RULED and t["rate"] <= MAX_RATE and t["T"] <= outlier_m + 1e-12]
    chosen = max(eligible, key=lambda t: t["T"])["T"] if eligible else None
    pairs = len({(r["dataset"], r["target"]) for r in rows})
    md = ["# Paper 004's threshold T, chosen on the tune split", "",
          f"{pairs} tune-split frame pairs ({', '.join(sorted({r['dataset'] for r in rows}))}). Rule: the largest T, up "
          f"to the {100 * outlier_m:.0f} cm that defines an outlier, at which `{RULED}` (constrained matching + RANSAC) keeps "
          f"at most {100 * MAX_RATE:.0f}% outliers (kept matches more than {100 * outlier_m:.0f} cm off under the true "
          "motion).", ""]
    lines = []
    for t in table:
        mark = "**chosen**" if t["variant"] == RULED and t["T"] == chosen else ""
        lines.append([f"`{t['variant']}`", f"{100 * t['T']:.1f}", t['outliers'], t['kept'], f"{100 * t['rate']:.2f}%",
                     f"{t['ok']} / {t['pairs']}", t['success'], mark])
    md += markdown.table(["variant", "T [cm]", "outliers left", "kept", "outlier rate", "pairs estimated",
                          "pairs ok", ""], "lrrrrrrl", lines)
    verdict = (f"T = {100 * chosen:.1f} cm" if chosen is not None else
               "no T keeps constrained RANSAC under the rate: nothing chosen")
    md += ["", f"Verdict: the tune split chooses {verdict}.", ""]
    path = os.path.join(results, "threshold.md")
    write_atomic(path, "\n".join(md))
    print(f"{path}: {verdict}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
