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
import splits  # noqa: E402


def main(results):
    runs = [r for r in csv.DictReader(open(os.path.join(results, "runs.csv"))) if r["status"] == "ok"]
    out = ["# Paper 003, Figs. 6-7: NDT with vs without the SURF feature guess (surf_ndt)", "",
           "Success: the pair's relative pose within the experiment's thresholds of ground truth. Errors: medians "
           "over the pairs with ground truth. NDT ms: median thread time of the ndt stage per pair.", ""]
    rows = []
    for r in runs:
        ndt = float(r["p50_ms_pair.ndt"]) if r.get("p50_ms_pair.ndt") else float("nan")
        ok, gt = int(r["pairs_gt_ok"]), int(r["pairs_with_gt"])
        ate = float(r["ate_rmse_m"]) * 100 if r["ate_rmse_m"] else float("nan")
        rows.append([splits.mark(r['dataset'], r.get('split')), r['method'], f"{ok} / {gt}",
                     f"{100.0 * ok / gt if gt else float('nan'):.1f}", f"{float(r['pair_trans_err_median_cm']):.2f}",
                     f"{float(r['pair_rot_err_median_deg']):.2f}", f"{ate:.2f}", '-' if ndt != ndt else f'{ndt:.1f}'])
    out += markdown.table(["dataset", "variant", "pairs ok / with GT", "success [%]", "median trans err [cm]",
                           "median rot err [deg]", "ATE RMSE [cm]", "NDT ms / pair"], "llrrrrrr", rows)
    if any(r.get("split") == "tune" for r in runs):
        out += ["", splits.NOTE]
    path = os.path.join(results, "ndt_init.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(path + ".tmp", path)
    print("wrote " + path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/paper003_ndt_init")
