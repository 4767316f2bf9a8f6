#!/usr/bin/env python3
"""The table of scripts/scale.sh: per method and sequence length, wall time per phase (frames, pairs, global step,
total) and peak heap, a cell that ran out of time marked so, and per column the growth exponent b of y = a n^b
fitted over the lengths that finished (rgbd-bench stats' growth_exponent). An exponent above 1.2 is marked.

usage: /usr/bin/python3 scripts/scale_table.py RESULTS_DIR   (writes RESULTS_DIR/scale.md and prints it)
"""
import csv
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness_stats  # noqa: E402
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

COLUMNS = [("frame_phase_s", "frames [s]"), ("pair_phase_s", "pairs [s]"), ("global_phase_s", "global [s]"),
           ("total_s", "total [s]"), ("heap_peak_mib", "heap peak [MiB]")]
LIMIT = 1.2


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    folder = sys.argv[1]
    with open(os.path.join(folder, "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    by_method = {}
    for r in runs:
        m = re.match(r".*_n(\d+)$", r["dataset"])
        if m:
            by_method.setdefault(r["method"], []).append((int(m.group(1)), r))
    rows = []
    for method, cells in by_method.items():
        cells.sort(key=lambda c: c[0])
        finished = [(n, r) for n, r in cells if r["status"] == "ok"]
        for n, r in cells:
            state = "ok" if r["status"] == "ok" else ("timed out" if "timeout" in r.get("note", "") else "failed")
            cols = [method, str(n), state] + [("–" if number(r.get(c)) is None else f"{number(r.get(c)):.1f}") for c, _ in COLUMNS]
            rows.append(cols)
        exps = []
        for c, _ in COLUMNS:
            pts = [(n, number(r.get(c))) for n, r in finished if number(r.get(c)) not in (None, 0.0)]
            b = harness_stats.growth_exponent([p[0] for p in pts], [p[1] for p in pts]) if len(pts) >= 2 else None
            exps.append("–" if b is None else f"**{b:.2f}**" if b > LIMIT else f"{b:.2f}")
        sizes = ", ".join(str(n) for n, _ in finished)
        rows.append([method, "exponent", f"over {sizes or 'no finished size'}"] + exps)
    header = ["method", "frames", "state"] + [h for _, h in COLUMNS]
    text = ("# Cost against the sequence length\n\nWritten by `scripts/scale_table.py` from `runs.csv` of this folder "
            f"(`scripts/scale.sh`). Exponents above {LIMIT} in bold; a size that timed out or failed is left out of its "
            "method's fit.\n\n" + "\n".join(markdown.table(header, "lll" + "r" * len(COLUMNS), rows)) + "\n")
    write_atomic(os.path.join(folder, "scale.md"), text)
    print(text)


if __name__ == "__main__":
    main()
