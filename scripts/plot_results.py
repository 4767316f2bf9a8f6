#!/usr/bin/env python3
"""Plots of one results folder, drawn by `rgbd-bench report RESULTS` as its last step. The harness first
writes every number the figures show that is not a column of its tables: plots/trajectory_errors.csv (the
ATE's aligned positions, with the TUM tools' rules), plots/trajectory_ate.csv (each run's ATE RMSE),
plots/pair_error_medians.csv (the per-pair ranking) and summary.json (speedups, stage medians, frames).
This script computes no statistic: it selects, sorts and draws.

Each figure is written as PNG and SVG under RESULTS/plots/, only from numbers in the folder's files:
  trajectory_<dataset>   top-down view, ground truth and each method's aligned estimate
                         (trajectory_errors.csv; the two axes along which the true path spreads most),
                         scaled to the truth's extent plus a margin: a method that leaves it is clipped and
                         named as diverged; more than 6 methods: one small panel each, best ATE first
  ate_time_<dataset>     translational ATE residual over time, the best 6 methods (trajectory_errors.csv)
  pair_error_<dataset>   cumulative distribution of per-pair translation and rotation errors (the best 6
                         methods by median error); a pair the
                         method failed counts as an infinite error, so a curve ending below 1 shows them
                         (pairs.csv, serial first repeat)
  stage_times_<dataset>  median ms per frame and per pair of each stage, stacked (runs.csv, lowest thread count)
  speedup_threads        speedup and efficiency vs threads per method and dataset (summary.json: the paired speedup)
  speedup_frames         speedup and efficiency vs frames at the largest thread count, where one method ran on
                         datasets of several lengths (paper 000's Table I)
  outliers               outliers left per matcher and estimator (pairwise.csv, paper 004's sec. 7.1)
  pairwise_<dataset>_*   perturbation CDFs of `rgbd-bench pairwise` folders (scripts/plot_pairwise.py)
Paper methods are drawn solid in cool colours, library baselines dashed in warm ones.
A figure whose data is absent is skipped. Prints the files written.
usage: /usr/bin/python3 scripts/plot_results.py RESULTS
"""
import csv
import math
import json
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_pairwise  # noqa: E402

WRITTEN = []


def read(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def family(dataset):
    """Datasets named <family>_nNN are one sequence cut to several lengths (paper 000's Table I)."""
    return re.sub(r"_n\d+$", "", dataset)


def shown_datasets(frames_by_dataset):
    """Per-dataset figures: every dataset, but only the longest cut of each family."""
    best = {}
    for d, f in frames_by_dataset.items():
        if family(d) not in best or f > frames_by_dataset[best[family(d)]]:
            best[family(d)] = d
    return set(best.values())


def num(text):
    try:
        v = float(text)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def save(fig, out, name):
    # Leave room for a two-line figure title above the panels.
    fig.tight_layout(rect=(0, 0, 1, 0.94) if fig._suptitle is not None else None)
    for ext in ("png", "svg"):
        path = os.path.join(out, f"{name}.{ext}")
        fig.savefig(path, dpi=110)
        WRITTEN.append(path)
    plt.close(fig)


# Families keep apart in every figure: the paper methods in solid cool colours, the library baselines
# dashed in warm ones, anything else (the template method) dotted grey.
PAPER_COLOURS = ["#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#0b3d91", "#7fbf7b", "#5e3c99", "#4dac26"]
BASELINE_COLOURS = ["#ff7f0e", "#d62728", "#8c564b", "#e377c2", "#bcbd22", "#f4a582", "#b2182b", "#fdb863",
                    "#c49c94", "#ff9896", "#dbdb8d", "#7f3b08"]
MAX_LINES = 6  # more methods than this: small multiples (trajectories) or the best MAX_LINES (other plots)
LIMITS = {}  # figure name -> ((xmin, xmax), (ymin, ymax)) of its axes, for the tests
DIVERGED = {}  # figure name -> the methods named as diverged in it


def method_family(key):
    if key.startswith(("open3d_", "pcl_")):
        return "baseline"
    return "other" if key.startswith("template_") else "paper"


def styles(methods, keys=None):
    """method -> dict(color, ls) by family; `keys` maps a method label to its registry key."""
    keys = keys or {}
    count = defaultdict(int)
    out = {}
    # Colours follow runs.csv's method order, so a method keeps its colour in every figure.
    for m in list(dict.fromkeys(list(keys) + list(methods))):
        fam = method_family(keys.get(m, m))
        i = count[fam]
        count[fam] += 1
        if fam == "paper":
            out[m] = {"color": PAPER_COLOURS[i % len(PAPER_COLOURS)], "ls": "-"}
        elif fam == "baseline":
            out[m] = {"color": BASELINE_COLOURS[i % len(BASELINE_COLOURS)], "ls": "--"}
        else:
            out[m] = {"color": "#7f7f7f", "ls": ":"}
    return {m: out[m] for m in methods}


def trajectory_limits(gt_a, gt_b, margin_frac=0.25, min_margin=0.1):
    """The ground truth's extent on two axes plus a margin (a quarter of the larger extent, at least
    10 cm), as a square window so that the aspect stays equal: ((xmin, xmax), (ymin, ymax))."""
    ca, cb = 0.5 * (min(gt_a) + max(gt_a)), 0.5 * (min(gt_b) + max(gt_b))
    extent = max(max(gt_a) - min(gt_a), max(gt_b) - min(gt_b))
    half = 0.5 * extent + max(margin_frac * extent, min_margin)
    return (ca - half, ca + half), (cb - half, cb + half)


def leaves(xs, ys, limits):
    (x0, x1), (y0, y1) = limits
    return any(not (x0 <= x <= x1 and y0 <= y <= y1) for x, y in zip(xs, ys))


def named(methods, at_most=3):
    """A list of names for a title: the first few, then how many more."""
    return ", ".join(methods[:at_most]) + (f" and {len(methods) - at_most} more" if len(methods) > at_most else "")


def ranked(methods, score):
    """Methods best first by score (lower is better; None last)."""
    return sorted(methods, key=lambda m: (score(m) is None, score(m) if score(m) is not None else 0))


def trajectories(rows, out, keys=None, ates=None):
    """`ates`: {(method, dataset): ATE RMSE [m]} of the runs drawn (plots/trajectory_ate.csv)."""
    ates = ates or {}
    by_dataset = defaultdict(lambda: defaultdict(list))
    for r in rows:
        by_dataset[r["dataset"]][r["method"]].append(r)
    shown = shown_datasets({d: max(len(v) for v in m.values()) for d, m in by_dataset.items()})
    for dataset, methods in by_dataset.items():
        if dataset not in shown:
            continue
        # The ground truth of the run with the most frames; the two axes it spreads most along. The axes
        # are the truth's extent plus a margin: a method that leaves it is clipped and named as diverged.
        longest = max(methods.values(), key=len)
        gt = [[float(r[f"gt_{a}"]) for a in "xyz"] for r in longest]
        spread = [max(p[k] for p in gt) - min(p[k] for p in gt) for k in range(3)]
        ax_a, ax_b = sorted(sorted(range(3), key=lambda k: -spread[k])[:2])
        names = "xyz"
        st = styles(list(methods), keys)
        lim = trajectory_limits([p[ax_a] for p in gt], [p[ax_b] for p in gt])
        rms = {m: ates.get((m, dataset)) for m in methods}
        order = ranked(list(methods), lambda m: rms[m])
        est = {m: ([float(r[f"est_{names[ax_a]}"]) for r in rs], [float(r[f"est_{names[ax_b]}"]) for r in rs])
               for m, rs in methods.items()}
        diverged = [m for m in order if leaves(*est[m], lim)]

        def label(m, clipped=True):
            return f"{m} ({100 * rms[m]:.1f} cm)" + ((" - diverged, clipped" if clipped else " - diverged")
                                                      if m in diverged else "")

        small = len(order) > MAX_LINES
        cols = 4 if small else 1
        rows_n = math.ceil(len(order) / cols) if small else 1
        fig, axes = plt.subplots(rows_n, cols, figsize=(3.2 * cols + 0.6, 3.2 * rows_n + 0.8) if small else (7, 6),
                                 squeeze=False)
        panels = [[m] for m in order] if small else [order]
        for ax, panel in zip(axes.flat, panels):
            ax.plot([p[ax_a] for p in gt], [p[ax_b] for p in gt], color="black", lw=2.2, label="ground truth")
            for m in panel:
                ax.plot(*est[m], lw=1.2, marker=".", ms=3, label=label(m), **st[m])
            ax.set_xlim(*lim[0])
            ax.set_ylim(*lim[1])
            ax.set_aspect("equal", adjustable="box")
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=6 if small else 8)
            if small:
                ax.set_title(label(panel[0]), fontsize=7, color="#b2182b" if panel[0] in diverged else "black")
            else:
                ax.legend(fontsize=6, loc="best")
        for ax in list(axes.flat)[len(panels):]:
            ax.axis("off")
        for ax in axes[-1]:
            ax.set_xlabel(f"{names[ax_a]} [m]", fontsize=8)
        for ax in axes[:, 0]:
            ax.set_ylabel(f"{names[ax_b]} [m]", fontsize=8)
        title = f"{dataset}: trajectories after the ATE's alignment (top-down), best ATE first"
        if diverged:
            title += f"\n{len(diverged)} diverged (leave the ground truth's extent): {', '.join(diverged)}"
        fig.suptitle(title, fontsize=9)
        LIMITS[f"trajectory_{dataset}"] = (tuple(axes.flat[0].get_xlim()), tuple(axes.flat[0].get_ylim()))
        DIVERGED[f"trajectory_{dataset}"] = diverged
        save(fig, out, f"trajectory_{dataset}")

        # Error over time: the best MAX_LINES methods; the rest are named in the title.
        best = order[:MAX_LINES]
        fig, ax = plt.subplots(figsize=(8, 4))
        for m in best:
            rs = methods[m]
            ax.plot([float(r["t_s"]) for r in rs], [100 * float(r["err_m"]) for r in rs], lw=1.2,
                    label=label(m, clipped=False), **st[m])
        ax.set_xlabel("time since the first frame [s]")
        ax.set_ylabel("translational ATE residual [cm]")
        ax.set_ylim(0, None)  # linear: the best methods only, so no diverged curve stretches the axis
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="upper left", ncol=2)
        title = f"{dataset}: translational error over time"
        if len(order) > len(best):
            title += f"\nbest {len(best)} of {len(order)} by ATE; not shown: {named(order[len(best):])}"
        ax.set_title(title, fontsize=8)
        save(fig, out, f"ate_time_{dataset}")


def serial_first(rows):
    """Rows of the serial (lowest thread count) first repeat of each (method, dataset)."""
    lowest = {}
    for r in rows:
        k = (r["method"], r["dataset"])
        lowest[k] = min(lowest.get(k, 10**9), int(r["threads"]))
    return [r for r in rows if int(r["threads"]) == lowest[(r["method"], r["dataset"])] and r["repeat"] == "0"]


def pair_errors(rows, out, keys=None, medians=None):
    """`medians`: {(dataset, method): the error the harness ranks the method by} (plots/pair_error_medians.csv)."""
    medians = medians or {}
    rows = [r for r in serial_first(rows) if r.get("has_gt") == "1"]
    counts = defaultdict(int)
    for r in rows:
        counts[r["dataset"]] += 1
    shown = shown_datasets(counts)
    for dataset in dict.fromkeys(r["dataset"] for r in rows):
        if dataset not in shown:
            continue
        mine = [r for r in rows if r["dataset"] == dataset]
        methods = list(dict.fromkeys(r["method"] for r in mine))
        if len(mine) < 2:
            continue

        order = ranked(methods, lambda m: medians.get((dataset, m)))
        best = order[:MAX_LINES]
        st = styles(methods, keys)
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
        for ax, (key, unit, limit) in zip(axes, (("trans_err_cm", "translation error [cm]", 10.0),
                                                 ("rot_err_deg", "rotation error [deg]", 5.0))):
            for m in best:
                values = sorted(num(r[key]) if r["method_ok"] == "1" and num(r[key]) is not None else math.inf
                                for r in mine if r["method"] == m)
                finite = [v for v in values if v != math.inf]
                ax.step([0.0] + finite, [0.0] + [(i + 1) / len(values) for i in range(len(finite))], where="post",
                        label=m, **st[m])
            ax.set_xlabel(unit)
            ax.set_xlim(0, limit)
            ax.set_ylim(0, 1.02)
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("fraction of frame pairs")
        axes[1].legend(fontsize=6, loc="lower right")
        title = f"{dataset}: cumulative per-pair error against ground truth (failures never reach 1)"
        if len(order) > len(best):
            title += f"\nbest {len(best)} of {len(order)} by median error; not shown: {named(order[len(best):])}"
        fig.suptitle(title, fontsize=9)
        save(fig, out, f"pair_error_{dataset}")


def summary_cells(summary):
    """{(method, dataset, threads): summary.json's cell}."""
    return {(c["method"], c["dataset"], c["threads"]): c for c in (summary or {}).get("cells", [])}


def stage_times(runs, out, summary):
    cells = summary_cells(summary)
    ok = [r for r in runs if r["status"] == "ok"]
    stages = [k for k in (ok[0].keys() if ok else []) if k.startswith(("ms_per_frame.", "ms_per_pair."))]
    shown = shown_datasets({r["dataset"]: num(r["frames"]) or 0 for r in ok})
    for dataset in dict.fromkeys(r["dataset"] for r in ok):
        if dataset not in shown:
            continue
        mine = [r for r in ok if r["dataset"] == dataset]
        lowest = min(int(r["threads"]) for r in mine)
        mine = [r for r in mine if int(r["threads"]) == lowest]
        methods = list(dict.fromkeys(r["method"] for r in mine))
        def median_of(m, s):  # the stage's median over the repeats, summary.json's
            return cells.get((m, dataset, lowest), {}).get("stage_ms", {}).get(s)

        used = [s for s in stages if any(median_of(m, s) for m in methods)]
        if not used:
            continue
        cmap = plt.get_cmap("tab20")
        fig, ax = plt.subplots(figsize=(max(6, 0.55 * len(methods) + 3) + 2.5, 4.8))
        bottom = [0.0] * len(methods)
        for i, s in enumerate(used):
            h = [median_of(m, s) or 0.0 for m in methods]
            kind, name = s.split(".", 1)
            ax.bar(range(len(methods)), h, bottom=bottom, color=cmap(i % 20),
                   label=f"{name} (per {'frame' if kind == 'ms_per_frame' else 'pair'})")
            bottom = [b + v for b, v in zip(bottom, h)]
        ax.set_xticks(range(len(methods)))
        ax.set_xticklabels(methods, rotation=40, ha="right", fontsize=7)
        ax.set_ylabel("median time [ms per frame + ms per pair]")
        ax.set_title(f"{dataset}: time per stage ({lowest} thread{'s' if lowest > 1 else ''}, median over repeats)")
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1))
        ax.grid(axis="y", alpha=0.3)
        save(fig, out, f"stage_times_{dataset}")


def speedups(runs, out, summary):
    ok = [r for r in runs if r["status"] == "ok" and num(r.get("total_s"))]
    groups = defaultdict(list)
    for r in ok:
        groups[(r["method"], r["dataset"], int(r["threads"]))].append(r)
    cells = summary_cells(summary)
    frames = {(m, d): cells.get((m, d, t), {}).get("accuracy", {}).get("frames") for (m, d, t) in groups}
    # The speedup as summary.json gives it (the harness's one definition: the median of each repeat's own
    # serial / parallel ratio), never recomputed here.
    series = defaultdict(dict)  # (method, dataset) -> threads -> speedup
    for sp in (summary or {}).get("speedups", []):
        if sp.get("speedup") is not None and (sp["method"], sp["dataset"]) in frames:
            series[(sp["method"], sp["dataset"])][sp["threads"]] = sp["speedup"]
    if not series:
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.6))
    thread_counts = sorted({t for v in series.values() for t in v})
    if len(thread_counts) > 1 and len(series) <= 16:  # several thread counts: lines
        for (m, d), by_t in sorted(series.items()):
            ts = [1] + sorted(by_t)
            sp = [1.0] + [by_t[t] for t in ts[1:]]
            a.plot(ts, sp, marker="o", label=f"{m} / {d}")
            b.plot(ts, [s / t for s, t in zip(sp, ts)], marker="o")
        a.plot([1] + thread_counts, [1] + thread_counts, "k--", lw=0.8, label="ideal")
        for ax in (a, b):
            ax.set_xlabel("threads")
    else:  # one parallel thread count: bars per method, one per dataset
        tmax = thread_counts[-1]
        methods = list(dict.fromkeys(m for m, _ in series))
        shown = shown_datasets({d: frames[(m, d)] or 0 for m, d in series})
        datasets = [d for d in dict.fromkeys(d for _, d in series) if d in shown]
        width = 0.8 / max(1, len(datasets))
        for j, d in enumerate(datasets):
            xs = [i + (j - (len(datasets) - 1) / 2) * width for i in range(len(methods))]
            sp = [series.get((m, d), {}).get(tmax, 0.0) for m in methods]
            a.bar(xs, sp, width=width, label=d)
            b.bar(xs, [v / tmax for v in sp], width=width)
        a.axhline(tmax, color="k", ls="--", lw=0.8, label="ideal")
        for ax in (a, b):
            ax.set_xticks(range(len(methods)))
            ax.set_xticklabels(methods, rotation=40, ha="right", fontsize=7)
        a.set_title(f"{tmax} threads vs 1", fontsize=9)
    a.set_ylabel("speedup (serial / parallel wall time)")
    b.set_ylabel("efficiency (speedup / threads)")
    b.set_ylim(0, 1.3)
    for ax in (a, b):
        ax.grid(alpha=0.3)
    a.legend(fontsize=5, loc="upper left")
    fig.suptitle("parallel speedup and efficiency vs threads (medians over repeats)")
    save(fig, out, "speedup_threads")

    # Speedup vs frames: one method on a family of cuts of one sequence (paper 000's Table I).
    families = defaultdict(list)
    for (m, d), by_t in series.items():
        if family(d) != d:
            families[(m, family(d))].append((frames[(m, d)], d))
    families = {k: sorted(v) for k, v in families.items() if len(v) >= 3}
    if not families:
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (m, fam), pts in families.items():
        tmax = max(series[(m, pts[0][1])])
        xs = [f for f, _ in pts]
        sp = [series[(m, d)].get(tmax) for _, d in pts]
        a.plot(xs, sp, marker="o", label=f"{m} / {fam} ({tmax} threads)")
        b.plot(xs, [v / tmax if v else None for v in sp], marker="o")
    a.set_xlabel("frames")
    a.set_ylabel("speedup (serial / parallel wall time)")
    b.set_xlabel("frames")
    b.set_ylabel("efficiency (speedup / threads)")
    b.set_ylim(0, 1.3)
    for ax in (a, b):
        ax.grid(alpha=0.3)
    a.legend(fontsize=6)
    fig.suptitle("parallel speedup and efficiency vs sequence length")
    save(fig, out, "speedup_frames")


def outliers(pairwise, out):
    rows = [r for r in pairwise if r.get("gt_outliers") not in (None, "")]
    if not rows:
        return
    methods = list(dict.fromkeys(r["method"] for r in rows))
    datasets = list(dict.fromkeys(r["dataset"] for r in rows))
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(methods) + 2), 4.5))
    bottom = [0] * len(methods)
    for i, d in enumerate(datasets):
        h = [sum(int(r["gt_outliers"]) for r in rows if r["method"] == m and r["dataset"] == d) for m in methods]
        ax.bar(range(len(methods)), h, bottom=bottom, label=d, color=plt.get_cmap("tab10")(i))
        bottom = [b + v for b, v in zip(bottom, h)]
    for i, total in enumerate(bottom):
        ax.text(i, total, str(total), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels(methods, rotation=30, ha="right", fontsize=8)
    pairs = len({(r["dataset"], r["target"], r["source"]) for r in pairwise})
    ax.set_ylabel(f"outliers left among kept matches (sum over {pairs} pairs)")
    ax.set_title("ground-truth outliers left per matcher and estimator")
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    save(fig, out, "outliers")


def main(results):
    out = os.path.join(results, "plots")
    os.makedirs(out, exist_ok=True)
    runs = read(os.path.join(results, "runs.csv"))
    keys = {r["method"]: r.get("method_key", r["method"]) for r in runs}
    summary_path = os.path.join(results, "summary.json")
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else None
    ates = {(r["method"], r["dataset"]): num(r["ate_rmse_m"]) for r in read(os.path.join(out, "trajectory_ate.csv"))}
    trajectories(read(os.path.join(out, "trajectory_errors.csv")), out, keys, ates)
    medians = {(r["dataset"], r["method"]): float(r["median_trans_err_cm"])
               for r in read(os.path.join(out, "pair_error_medians.csv"))}
    pair_errors(read(os.path.join(results, "pairs.csv")), out, keys, medians)
    stage_times(runs, out, summary)
    speedups(runs, out, summary)
    pairwise = read(os.path.join(results, "pairwise.csv"))
    outliers(pairwise, out)
    if any(r.get("magnitude") for r in pairwise) and len({r["magnitude"] for r in pairwise}) > 1:
        plot_pairwise.main(results)
    print("\n".join(WRITTEN))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
