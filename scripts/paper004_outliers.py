#!/usr/bin/env python3
"""Paper 004's sec. 7.1 outlier table from a results folder of experiments/paper004_outliers.yaml.

Per estimator and matcher, summed over the drawn frame pairs: ground-truth outliers left among the kept
correspondences, inliers kept, pairs estimated, pairs within the success thresholds, median pose error
and median time per pair. Numbers come from pairwise.csv unchanged; the published counts are printed
beside. Writes RESULTS/outliers.md and RESULTS/outliers.csv (per method and dataset: the outliers left and the
correspondences kept, what the reproduction report reads), each atomically.
usage: /usr/bin/python3 scripts/paper004_outliers.py results/paper004_outliers
"""
import csv
import io
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness_stats as hs  # noqa: E402
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402
import splits  # noqa: E402

PUBLISHED = {"ransac": "121", "msac": "109", "mlesac": "113"}


def median(values):
    """The harness's median of the finite values; NaN (printed "nan") when there is none."""
    m = hs.median(v for v in values if v == v)
    return float("nan") if m is None else m


def main(results):
    rows = [r for r in csv.DictReader(open(os.path.join(results, "pairwise.csv"))) if r.get("magnitude")]
    pairs = len({(r["dataset"], r["target"]) for r in rows})
    out = ["# Paper 004, sec. 7.1: outliers left after robust estimation", "",
           f"{pairs} frame pairs ({', '.join(sorted({r['dataset'] for r in rows}))}). An outlier is a kept correspondence "
           "whose points are more than the experiment's outlier distance apart under the ground-truth motion.", ""]
    summary = []
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        matcher, estimator = method.split("_", 1)
        outliers = sum(int(r["gt_outliers"]) for r in mine if r.get("gt_outliers"))
        kept = sum(int(r["kept"]) for r in mine if r.get("kept"))
        ok = sum(r["ok"] == "1" for r in mine)
        success = sum(r["success"] == "1" for r in mine)
        terr = median([float(r["trans_err_cm"]) for r in mine if r.get("trans_err_cm")])
        rerr = median([float(r["rot_err_deg"]) for r in mine if r.get("rot_err_deg")])
        ms = median([float(r["ms"]) for r in mine if r.get("ms")])
        published = PUBLISHED[estimator] if matcher == "plain" else "0"
        summary.append([matcher, estimator, outliers, published, kept, f"{ok} / {len(mine)}", success,
                     f"{terr:.2f}", f"{rerr:.3f}", f"{ms:.1f}"])
    out += markdown.table(["matcher", "estimator", "outliers left", "published", "correspondences kept", "pairs estimated",
                           "pairs ok", "median trans err [cm]", "median rot err [deg]", "median ms / pair"], "ll" + "r" * 8, summary)
    out += ["", "Published: Lu et al. (paper 004), 80 image pairs of their own Kinect recordings; the constrained "
            "matcher's 0 is for all three estimators.", "",
            "## Outliers left per dataset", "",
            "Outliers / correspondences kept, per method and dataset (the synthetic sequence's ground truth is exact; "
            "TUM's is motion capture on its own clock, see `rgbd-bench time-offset`).", ""]
    datasets = sorted({r["dataset"] for r in rows})
    split = {r["dataset"]: r.get("split", "") for r in rows}
    counts = dataset_counts(rows, datasets)
    per_dataset = [[method] + [f"{c['outliers']} / {c['kept']}" for c in counts if c["method"] == method]
                   for method in dict.fromkeys(c["method"] for c in counts)]
    out += markdown.table(["method"] + [splits.mark(d, split[d]) for d in datasets], "l" + "r" * len(datasets), per_dataset)
    if any(split[d] == "tune" for d in datasets):
        out += ["", splits.NOTE]
    if any(split[d] == "mixed" for d in datasets):
        out += ["", splits.MIXED_NOTE]
    table = io.StringIO()
    writer = csv.DictWriter(table, ["method", "dataset", "split", "outliers", "kept"], lineterminator="\n")
    writer.writeheader()
    writer.writerows({**c, "split": split[c["dataset"]]} for c in counts)
    for name, text in (("outliers.md", "\n".join(out) + "\n"), ("outliers.csv", table.getvalue())):
        write_atomic(os.path.join(results, name), text)
        print(os.path.join(results, name))


def dataset_counts(rows, datasets):
    """Per method (in pairwise.csv's order) and dataset: the ground-truth outliers left and the correspondences
    kept, summed over the dataset's pairs."""
    out = []
    for method in dict.fromkeys(r["method"] for r in rows):
        for d in datasets:
            mine = [r for r in rows if r["method"] == method and r["dataset"] == d]
            out.append({"method": method, "dataset": d,
                        "outliers": sum(int(r["gt_outliers"]) for r in mine if r.get("gt_outliers")),
                        "kept": sum(int(r["kept"]) for r in mine if r.get("kept"))})
    return out


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
