#!/usr/bin/env python3
"""Paper 004's sec. 7.1 outlier table from a results folder of experiments/paper004_outliers.yaml.

Per estimator and matcher, summed over the drawn frame pairs: ground-truth outliers left among the kept
correspondences, inliers kept, pairs estimated, pairs within the success thresholds, median pose error
and median time per pair, each as the harness wrote it in summary.json (`pairwise`, from pairwise.csv);
the published counts are printed beside. Writes RESULTS/outliers.md and RESULTS/outliers.csv (per method and dataset: the outliers left and the
correspondences kept, what the reproduction report reads), each atomically.
usage: /usr/bin/python3 scripts/paper004_outliers.py results/paper004_outliers
"""
import csv
import io
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

PUBLISHED = {"ransac": "121", "msac": "109", "mlesac": "113"}


def number(x):
    return float("nan") if x is None else float(x)


def main(results):
    rows = [r for r in csv.DictReader(open(os.path.join(results, "pairwise.csv"))) if r.get("magnitude")]
    summary = json.load(open(os.path.join(results, "summary.json")))
    pairs = len({(r["dataset"], r["target"]) for r in rows})
    out = ["# Paper 004, sec. 7.1: outliers left after robust estimation", "",
           f"{pairs} frame pairs ({', '.join(sorted({r['dataset'] for r in rows}))}). An outlier is a kept correspondence "
           "whose points are more than the experiment's outlier distance apart under the ground-truth motion.", ""]
    table = []
    for m in summary["pairwise"]:
        matcher, estimator = m["method"].split("_", 1)
        published = PUBLISHED[estimator] if matcher == "plain" else "0"
        table.append([matcher, estimator, m["outliers"], published, m["kept"], f"{m['ok']} / {m['pairs']}", m["success"],
                      f"{number(m['trans_err_cm_median']):.2f}", f"{number(m['rot_err_deg_median']):.3f}",
                      f"{number(m['ms_median']):.1f}"])
    out += markdown.table(["matcher", "estimator", "outliers left", "published", "correspondences kept", "pairs estimated",
                           "pairs ok", "median trans err [cm]", "median rot err [deg]", "median ms / pair"], "ll" + "r" * 8, table)
    out += ["", "Published: Lu et al. (paper 004), 80 image pairs of their own Kinect recordings; the constrained "
            "matcher's 0 is for all three estimators.", "",
            "## Outliers left per dataset", "",
            "Outliers / correspondences kept, per method and dataset (the synthetic sequence's ground truth is exact; "
            "TUM's is motion capture on its own clock, see `rgbd-bench time-offset`).", ""]
    marks = {d["dataset"]: d for d in summary["datasets"]}
    datasets = sorted({r["dataset"] for r in rows})
    counts = [{"method": m["method"], **c} for m in summary["pairwise"] for c in m["datasets"]]
    per_dataset = [[m["method"]] + [f"{c['outliers']} / {c['kept']}" for c in m["datasets"]] for m in summary["pairwise"]]
    out += markdown.table(["method"] + [marks[d]["marked"] for d in datasets], "l" + "r" * len(datasets), per_dataset)
    for note in markdown.notes({marks[d]["split"] for d in datasets}, summary):
        out += ["", note]
    table = io.StringIO()
    writer = csv.DictWriter(table, ["method", "dataset", "split", "outliers", "kept"], lineterminator="\n")
    writer.writeheader()
    writer.writerows({**c, "split": marks[c["dataset"]]["split"]} for c in counts)
    for name, text in (("outliers.md", "\n".join(out) + "\n"), ("outliers.csv", table.getvalue())):
        write_atomic(os.path.join(results, name), text)
        print(os.path.join(results, name))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
