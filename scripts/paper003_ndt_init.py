#!/usr/bin/env python3
"""Paper 003's Figs. 6 vs 7 as a table, from a results folder of experiments/paper003_ndt_init.yaml.

For every dataset (increasing frame baseline) and variant (NDT from the feature guess, NDT from identity,
the guess alone, 3D RANSAC instead of the homography): pairs within the success thresholds of ground
truth, median translation / rotation error of the pairs, ATE, and median NDT time per pair. Every number
is a runs.csv column, printed unchanged (the medians are the harness's, harness/runner/results.cpp); written
to RESULTS/ndt_init.md (atomically).
usage: /usr/bin/python3 scripts/paper003_ndt_init.py results/paper003_ndt_init
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402


def variants(results):
    """The table's rows as numbers, one per finished run of runs.csv: dataset (marked on the tune split),
    variant, pairs within the thresholds and with ground truth, success (a fraction; None without ground
    truth), the pairs' median errors (cm, deg), ATE (m; None when not computed) and the median NDT thread time
    per pair (ms; None without an NDT stage). The reproduction report reads these, not the Markdown."""
    out = []
    marked = {d["dataset"]: d["marked"] for d in markdown.summary(results).get("datasets", [])}
    for r in csv.DictReader(open(os.path.join(results, "runs.csv"))):
        if r["status"] != "ok":
            continue
        ok, gt = int(r["pairs_gt_ok"]), int(r["pairs_with_gt"])
        out.append({"dataset": marked.get(r["dataset"], r["dataset"]), "split": r.get("split"), "variant": r["method"],
                    "ok": ok, "gt": gt, "success": ok / gt if gt else None,
                    "trans_cm": float(r["pair_trans_err_median_cm"]), "rot_deg": float(r["pair_rot_err_median_deg"]),
                    "ate_m": float(r["ate_rmse_m"]) if r["ate_rmse_m"] else None,
                    "ndt_ms": float(r["p50_ms_pair.ndt"]) if r.get("p50_ms_pair.ndt") else None})
    return out


def main(results):
    nan = float("nan")
    out = ["# Paper 003, Figs. 6-7: NDT with vs without the SURF feature guess (surf_ndt)", "",
           "Success: the pair's relative pose within the experiment's thresholds of ground truth. Errors: medians "
           "over the pairs with ground truth. NDT ms: median thread time of the ndt stage per pair.", ""]
    rows = []
    table = variants(results)
    for v in table:
        success = 100 * v["success"] if v["success"] is not None else nan
        ate = 100 * v["ate_m"] if v["ate_m"] is not None else nan
        rows.append([v["dataset"], v["variant"], f"{v['ok']} / {v['gt']}", f"{success:.1f}", f"{v['trans_cm']:.2f}",
                     f"{v['rot_deg']:.2f}", f"{ate:.2f}", "-" if v["ndt_ms"] is None else f"{v['ndt_ms']:.1f}"])
    out += markdown.table(["dataset", "variant", "pairs ok / with GT", "success [%]", "median trans err [cm]",
                           "median rot err [deg]", "ATE RMSE [cm]", "NDT ms / pair"], "llrrrrrr", rows)
    for note in markdown.notes({v["split"] for v in table}, markdown.summary(results)):
        out += ["", note]
    path = os.path.join(results, "ndt_init.md")
    write_atomic(path, "\n".join(out) + "\n")
    print("wrote " + path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/paper003_ndt_init")
