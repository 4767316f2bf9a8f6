#!/usr/bin/env python3
"""The report of a tuning sweep (experiments/tuning/*.yaml; the tuning protocol of docs/adding-a-method.md).

The sweep's rows say what they sweep in runs.csv's sweep columns (an experiment's `sweep:` entries):
sweep_parameter and sweep_value, and sweep_of, the entry's label. Where one default serves several
configurations of a method (sift_projection's delta: the paper's affine fit and rigid + RANSAC), each is
its own sweep entry with its own label, and each (entry, dataset) counts as one column. Per (method_key,
parameter): the curve (ATE RMSE per column, the score, pairs within the thresholds) and the value the
declared rule chooses:

  each value's score is the median over the tune datasets of its ATE relative to the best ATE any value
  reached on that dataset (1 = best everywhere), so that every dataset counts alike whatever its scale;
  the lowest score wins; scores within 2% of it count as tied, and among tied values the current default
  is kept (a difference inside run-to-run noise is no reason to move a default), else the one with more
  pairs within the thresholds.

Every run must be on the tune split (runs.csv `split`, from experiments/splits.yaml): a sweep that touches
other data is refused, so no default is chosen on the numbers that are then published. Every number comes
from summary.json's `sweeps` (the harness's ATE per column, score and pairs per value); this script applies
the tie rule and lays the table out.
Writes RESULTS/tuning.md and, with matplotlib, RESULTS/plots/tuning_<key>_<param>.png.
usage: /usr/bin/python3 scripts/tuning_report.py RESULTS_DIR [--rgbd-bench build/rgbd-bench]
"""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402

TIE = 0.02  # relative ATE difference below which two values are tied


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def defaults(binary):
    """{(key, param): default text} from `rgbd-bench methods --json` (no text scraped)."""
    out = subprocess.run([binary, "methods", "--json"], capture_output=True, text=True, check=True).stdout
    return {(m["key"], p["name"]): p["default"] for m in json.loads(out) for p in m["parameters"]}


def sweeps(results):
    """summary.json's `sweeps` (the harness writes it with the tables: `rgbd-bench report` rebuilds it)."""
    path = os.path.join(results, "summary.json")
    if not os.path.exists(path):
        raise SystemExit(f"{path}: missing (the harness writes it with the tables: rebuild them with `rgbd-bench report "
                         f"{results}`)")
    return json.load(open(path)).get("sweeps", [])


def finite(x):
    return math.nan if x is None else float(x)


def choose(points, default):
    """points: [(value_text, score, success)]; returns the chosen value text."""
    finite = [p for p in points if math.isfinite(p[1])]
    if not finite:
        return None
    best = min(p[1] for p in finite)
    tied = [p for p in finite if p[1] <= best * (1 + TIE)]
    for p in tied:
        if same_value(p[0], default):
            return p[0]
    return max(tied, key=lambda p: (p[2], -p[1]))[0]


def same_value(a, b):
    if a == b:
        return True
    x, y = number(a), number(b)
    return math.isfinite(x) and math.isfinite(y) and abs(x - y) <= 1e-12 * max(1.0, abs(x))


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    results = argv[1]
    binary = argv[argv.index("--rgbd-bench") + 1] if "--rgbd-bench" in argv else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "build", "rgbd-bench")
    runs = list(csv.DictReader(open(os.path.join(results, "runs.csv"))))
    off = sorted({(r["method"], r["dataset"], r.get("split", "")) for r in runs if r.get("split") != "tune"})
    if off:
        for m, d, s in off:
            print(f"refused: {m} ran on {d} (split '{s or 'unlisted'}'), not on the tune split", file=sys.stderr)
        return 1
    known = defaults(binary)
    found = sweeps(results)
    if not found:
        print(f"{results}: runs.csv has no sweep columns (no `sweep:` entry, or a folder written before experiments "
              "could declare one: re-run its experiment)", file=sys.stderr)
        return 1
    md = [f"# Tuning sweep: {os.path.basename(os.path.normpath(results))}", "",
          "Every run is on the tune split (experiments/splits.yaml). Rule: a value's score is the median over the "
          "tune datasets of its ATE relative to the best ATE of any value on that dataset (1 = best everywhere); the "
          f"lowest score wins, scores within {100 * TIE:.0f}% of it are tied, and a tie keeps the current default "
          "(else the value with more pairs within the thresholds).", ""]
    changes = []
    for sweep in found:
        key, param, datasets = sweep["method_key"], sweep["parameter"], sweep["columns"]
        default = known.get((key, param), "?")
        points, rows = [], []
        for v in sweep["values"]:
            per, score = [finite(x) for x in v["ate_rmse_m"]], finite(v["score"])
            ok, with_gt = finite(v["pairs_gt_ok"]), finite(v["pairs_with_gt"])
            points.append((v["value"], score, ok / with_gt if with_gt else float("nan")))
            rows.append((v["value"], per, score, ok, with_gt))
        chosen = choose(points, default)
        md += [f"## {key}: {param} (default {default})", ""]
        lines = []
        for value, per, med, ok, with_gt in rows:
            marks = []
            if same_value(value, default):
                marks.append("default")
            if value == chosen:
                marks.append("**chosen**")
            lines.append([value] + ["–" if not math.isfinite(x) else f"{100 * x:.2f}" for x in per] +
                         ['–' if not math.isfinite(med) else f'{med:.3f}', f"{ok:.0f} / {with_gt:.0f}", ', '.join(marks)])
        md += markdown.table([param] + [f"ATE {d} [cm]" for d in datasets] + ["score", "pairs ok", ""],
                             "r" * (len(datasets) + 3) + "l", lines)
        if chosen is None:
            verdict = "no value ran on every tune dataset: nothing chosen"
        elif same_value(chosen, default):
            verdict = f"the tune split keeps the default {default}"
        else:
            verdict = f"the tune split chooses {chosen}, not the default {default}: change the default"
            changes.append(f"{key}.{param}: {default} -> {chosen}")
        numeric = sorted(number(v) for v, _, _ in points if math.isfinite(number(v)))
        if chosen is not None and len(numeric) > 2 and number(chosen) in (numeric[0], numeric[-1]):
            verdict += " (at the edge of the swept range: the curve may go on falling beyond it, so extend the sweep)"
        md += ["", f"Verdict: {verdict}.", ""]
        plot(results, key, param, points, chosen)
    md += ["## Summary", "", ("Defaults to change: " + "; ".join(changes) + ".") if changes else
           "Every swept default is what the tune split chooses.", ""]
    tmp = os.path.join(results, "tuning.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(md))
    os.replace(tmp, os.path.join(results, "tuning.md"))
    print(f"wrote {os.path.join(results, 'tuning.md')}" + (f"; change: {'; '.join(changes)}" if changes else "; no change"))
    return 0


def plot(results, key, param, points, chosen):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    xs = [p for p in points if math.isfinite(number(p[0])) and math.isfinite(p[1])]
    if len(xs) < 2:
        return
    os.makedirs(os.path.join(results, "plots"), exist_ok=True)
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot([number(p[0]) for p in xs], [p[1] for p in xs], "o-", color="tab:blue")
    for p in xs:
        if p[0] == chosen:
            ax.plot([number(p[0])], [p[1]], "o", color="tab:red", markersize=10, label="chosen")
    ax.set_xlabel(param)
    ax.set_ylabel("score: median ATE / best ATE")
    ax.set_title(f"{key}: {param}")
    ax.legend()
    fig.tight_layout()
    out = os.path.join(results, "plots", f"tuning_{key}_{param}.png")
    fig.savefig(out + ".tmp.png", dpi=100)
    plt.close(fig)
    os.replace(out + ".tmp.png", out)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
