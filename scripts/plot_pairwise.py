#!/usr/bin/env python3
"""Cumulative error distributions of the pairwise perturbation benchmark, Pomerleau et al. 2013
style: one figure per dataset and error (translation, rotation), one panel per perturbation magnitude,
one curve per method. Failed estimates count as infinite errors, so a curve that stops below 1 shows
the share of failures. Reads RESULTS/pairwise.csv; writes RESULTS/plots/pairwise_<dataset>_<err>.png
and .svg. A plotting failure never touches the numeric results.
usage: /usr/bin/python3 scripts/plot_pairwise.py results/pairwise_perturbation
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(results):
    rows = [r for r in csv.DictReader(open(os.path.join(results, "pairwise.csv"))) if r.get("magnitude")]
    out = os.path.join(results, "plots")
    os.makedirs(out, exist_ok=True)
    datasets = sorted({r["dataset"] for r in rows})
    magnitudes = sorted({(int(r["magnitude"]), r["trans_m"], r["rot_deg"]) for r in rows})
    methods = list(dict.fromkeys(r["method"] for r in rows))
    written = []
    for d in datasets:
        for err, unit, limit in (("trans_err_cm", "translation error [cm]", 20.0), ("rot_err_deg", "rotation error [deg]", 10.0)):
            fig, axes = plt.subplots(1, len(magnitudes), figsize=(4.2 * len(magnitudes), 3.8), sharey=True, squeeze=False)
            for ax, (m, tm, rd) in zip(axes[0], magnitudes):
                for method in methods:
                    mine = [r for r in rows if r["dataset"] == d and r["method"] == method and int(r["magnitude"]) == m]
                    if not mine:
                        continue
                    values = sorted(float(r[err]) if r["ok"] == "1" and r[err] else float("inf") for r in mine)
                    finite = [v for v in values if v != float("inf")]
                    ys = [(i + 1) / len(values) for i in range(len(finite))]
                    ax.step([0.0] + finite, [0.0] + ys, where="post", label=method)
                ax.set_title(f"start {float(tm) * 100:.0f} cm / {float(rd):.0f} deg")
                ax.set_xlabel(unit)
                ax.set_xlim(0, limit)
                ax.set_ylim(0, 1.02)
                ax.grid(alpha=0.3)
            axes[0][0].set_ylabel("fraction of pairs")
            axes[0][-1].legend(fontsize=7, loc="lower right")
            fig.suptitle(f"pairwise perturbation benchmark, {d}: cumulative {unit.split(' [')[0]}")
            fig.tight_layout()
            for ext in ("png", "svg"):
                path = os.path.join(out, f"pairwise_{d}_{err.split('_')[0]}.{ext}")
                fig.savefig(path, dpi=110)
                written.append(path)
            plt.close(fig)
    print("\n".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
