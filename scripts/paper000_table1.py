#!/usr/bin/env python3
"""Paper 000's Table I and Figs 6-8 from a results folder of experiments/paper000_table1.yaml.

Writes RESULTS/table1.md (the paper's columns, our medians beside the published values) and
RESULTS/plots/fig{6,7,8}_*.{png,svg} (time, speedup and efficiency vs frames). Speedup = serial /
parallel wall time of the same run (paper eq 2); efficiency = speedup / cores (eq 3), with cores = the
parallel run's thread count. Numeric results never depend on the plots: table1.md is written first.
usage: /usr/bin/python3 scripts/paper000_table1.py results/paper000_table1
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

# Paper 000, Table I (8-core i7): frames -> (serial s, parallel s, speedup, efficiency %).
PAPER = {2: (16, 18, 0.89, 11.11), 3: (53, 29, 1.83, 22.84), 4: (73, 31, 2.35, 29.44), 5: (112, 38, 2.95, 36.84),
         6: (127, 35, 3.63, 45.36), 7: (150, 41, 3.66, 45.73), 8: (198, 54, 3.67, 45.83), 9: (209, 60, 3.48, 43.54),
         10: (216, 64, 3.38, 42.19), 16: (387, 109, 3.55, 44.38), 24: (595, 165, 3.61, 45.08),
         32: (802, 214, 3.75, 46.85), 40: (1009, 272, 3.71, 46.37)}


def table(results):
    """({sequence: [(frames, serial s, parallel s, speedup, efficiency %, threads, split)]}, the marked splits),
    from summary.json (written by the harness with every report): the medians and the speedup by its one
    definition, the median of each repeat's own serial / parallel ratio, computed in C++, not here. The
    reproduction report reads these, not the Markdown."""
    summary = json.load(open(os.path.join(results, "summary.json")))
    medians = {}  # (dataset, threads) -> median total_s over the repeats
    for c in summary["cells"]:
        if c["method"] == "sift_fpfh_icp" and "total_s" in c.get("measured", {}):
            medians[(c["dataset"], c["threads"])] = c["measured"]["total_s"]["median"]
    series = {}  # sequence -> frames -> (threads, speedup entry)
    for sp in summary["speedups"]:
        if sp["method"] != "sift_fpfh_icp" or sp["speedup"] is None:
            continue
        seq, n = sp["dataset"].rsplit("_n", 1)
        best = series.setdefault(seq, {}).get(int(n))
        if best is None or sp["threads"] > best["threads"]:
            series[seq][int(n)] = sp
    tables = {}
    for seq, by_n in sorted(series.items()):
        for n in sorted(by_n):
            sp = by_n[n]
            d, t = sp["dataset"], sp["threads"]
            if (d, 1) in medians and (d, t) in medians:
                tables.setdefault(seq, []).append((n, medians[(d, 1)], medians[(d, t)], sp["speedup"],
                                                   100 * sp["speedup"] / t, t, sp.get("split", "")))
    return tables, {row[6] for rows in tables.values() for row in rows}


def main(results):
    out = ["# Paper 000, Table I: serial vs parallel frame registration (sift_fpfh_icp)", "",
           "Ours (`summary.json`): serial and parallel are the medians of the repeats, serial = 1 thread, parallel = "
           "2 threads (this machine's cores), same process; the speedup is the median of each repeat's own serial / "
           "parallel ratio (the CI gate's definition), so it need not equal the ratio of the two medians. Paper: "
           "8-core i7 (its Table I).", ""]
    tables, marked = table(results)
    summary = markdown.summary(results)
    for seq, by_n in sorted(tables.items()):
        # Each row marked by its own split: the first 24 frames (every 5th) of fr1/xyz lie in its tune half,
        # 32 and 40 frames reach into the test half (mixed).
        rows = [[markdown.marked("%d" % n, split, summary), "%.2f" % s, "%.2f" % p, "%.2f" % speedup, "%.1f" % eff,
                 *PAPER.get(n, ("–",) * 4)] for n, s, p, speedup, eff, _, split in by_n]
        out += ["## " + seq, ""]
        out += markdown.table(["# frames", "serial [s]", "parallel [s]", "speedup", "efficiency [%]", "paper serial [s]",
                               "paper parallel [s]", "paper speedup", "paper efficiency [%]"], "r" * 9, rows)
        out.append("")
    for note in markdown.notes(marked, summary):
        out += [note, ""]
    write_atomic(os.path.join(results, "table1.md"), "\n".join(out) + "\n")
    print("\n".join(out))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print("plots skipped (matplotlib unavailable: %s); table1.md is complete" % e)
        return
    os.makedirs(os.path.join(results, "plots"), exist_ok=True)
    pn = sorted(PAPER)
    figs = [("fig6_time", "time [s]", lambda r: (r[1], r[2]), ([PAPER[n][0] for n in pn], [PAPER[n][1] for n in pn])),
            ("fig7_speedup", "speedup (serial / parallel)", lambda r: (r[3],), ([PAPER[n][2] for n in pn],)),
            ("fig8_efficiency", "efficiency [%]", lambda r: (r[4],), ([PAPER[n][3] for n in pn],))]
    for name, ylabel, pick, paper in figs:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for seq, rows_ in tables.items():
            ns = [r[0] for r in rows_]
            values = list(zip(*[pick(r) for r in rows_]))
            labels = ["serial", "parallel (2 threads)"] if len(values) == 2 else [""]
            for v, lab in zip(values, labels):
                ax.plot(ns, v, marker="o", label=("%s %s" % (seq, lab)).strip())
        for v, lab in zip(paper, ["paper serial", "paper parallel (8 cores)"] if len(paper) == 2 else ["paper (8 cores)"]):
            ax.plot(pn, v, linestyle="--", marker="x", label=lab)
        if name == "fig6_time":
            ax.set_yscale("log")
        ax.set_xlabel("number of frames (every 5th frame)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(results, "plots", name + "." + ext), dpi=110)
        plt.close(fig)
    print("plots: " + os.path.join(results, "plots"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/paper000_table1")
