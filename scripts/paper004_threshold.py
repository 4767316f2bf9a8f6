#!/usr/bin/env python3
"""Paper 004's estimator threshold T from the tune-split sweep experiments/tuning/paper004_threshold.yaml.

Per T (labels MATCHER_ESTIMATOR@T=VALUE): outliers left among the kept correspondences, the outlier
rate, pairs estimated and within the thresholds. The declared rule: the largest T, up to the outlier
distance (3 cm) that defines an outlier, at which constrained matching + RANSAC keeps at most 1% outliers. Refuses rows off the tune split (pairwise.csv `split`).
Writes RESULTS/threshold.md.
usage: /usr/bin/python3 scripts/paper004_threshold.py results/tuning/paper004_threshold
"""
import csv
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402

MAX_RATE = 0.01
OUTLIER_M = 0.03  # the experiment's success.outlier_cm: a T above it would call outliers inliers


def main(results):
    rows = [r for r in csv.DictReader(open(os.path.join(results, "pairwise.csv"))) if r.get("magnitude")]
    off = sorted({(r["dataset"], r.get("split", "")) for r in rows if r.get("split") != "tune"})
    if off:
        for d, s in off:
            print(f"refused: {d} is on split '{s or 'unlisted'}', not the tune split", file=sys.stderr)
        return 1
    table = []
    for label in dict.fromkeys(r["method"] for r in rows):
        m = re.match(r"^(\w+?)_(\w+)@T=([0-9.]+)$", label)
        if not m:
            continue
        mine = [r for r in rows if r["method"] == label]
        outliers = sum(int(r["gt_outliers"]) for r in mine if r.get("gt_outliers"))
        kept = sum(int(r["kept"]) for r in mine if r.get("kept"))
        table.append({"matcher": m.group(1), "estimator": m.group(2), "T": float(m.group(3)), "outliers": outliers,
                      "kept": kept, "rate": outliers / kept if kept else float("nan"),
                      "ok": sum(r["ok"] == "1" for r in mine), "success": sum(r["success"] == "1" for r in mine),
                      "pairs": len(mine)})
    table.sort(key=lambda t: (t["matcher"], t["estimator"], t["T"]))
    eligible = [t for t in table if t["matcher"] == "constrained" and t["estimator"] == "ransac" and t["rate"] <= MAX_RATE
                and t["T"] <= OUTLIER_M + 1e-12]
    chosen = max(eligible, key=lambda t: t["T"])["T"] if eligible else None
    pairs = len({(r["dataset"], r["target"]) for r in rows})
    md = ["# Paper 004's threshold T, chosen on the tune split", "",
          f"{pairs} tune-split frame pairs ({', '.join(sorted({r['dataset'] for r in rows}))}). Rule: the largest T, up "
          f"to the {100 * OUTLIER_M:.0f} cm that defines an outlier, at which constrained matching + RANSAC keeps at most "
          f"{100 * MAX_RATE:.0f}% outliers (kept matches more than {100 * OUTLIER_M:.0f} cm off under the true motion).", ""]
    lines = []
    for t in table:
        mark = "**chosen**" if t["matcher"] == "constrained" and t["estimator"] == "ransac" and t["T"] == chosen else ""
        lines.append([t['matcher'], t['estimator'], f"{100 * t['T']:.1f}", t['outliers'], t['kept'], f"{100 * t['rate']:.2f}%",
                     f"{t['ok']} / {t['pairs']}", t['success'], mark])
    md += markdown.table(["matcher", "estimator", "T [cm]", "outliers left", "kept", "outlier rate", "pairs estimated",
                          "pairs ok", ""], "llrrrrrrl", lines)
    verdict = (f"T = {100 * chosen:.1f} cm" if chosen is not None else
               "no T keeps constrained RANSAC under the rate: nothing chosen")
    md += ["", f"Verdict: the tune split chooses {verdict}.", ""]
    path = os.path.join(results, "threshold.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(md))
    os.replace(path + ".tmp", path)
    print(f"{path}: {verdict}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
