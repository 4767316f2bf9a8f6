#!/usr/bin/env python3
"""Decides the synthetic Kinect's new effects on the tune split by the rule experiments/tuning/kinect_depth_effects.yaml
declares before its run: per sequence (the stride offsets pooled) and method, the median per-pair rotation error
(pairs with ground truth, repeat 0: the pairs `rgbd-bench agreement` reads); the floor of a kind is the mean of
its two methods' medians. An effect is adopted when it brings the synthetic depth-only floor nearer the real one
by at least MARGIN and moves the colour floor away from the real one by no more than MARGIN. The medians, floors
and their spreads over the offsets are the harness's (`rgbd-bench floors`); this script applies the rule.

    scripts/kinect_effects_tuning.py results/tuning/kinect_depth_effects   # writes effects.md there
"""
import csv
import gzip
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

DEPTH_ONLY = ("open3d_icp_point_to_plane", "pcl_icp_point_to_plane")
COLOUR = ("harris_surf_constrained", "open3d_colored_icp")
MARGIN = 0.05  # deg
REAL = "fr1_xyz_tune"


def read_pairs(folder):
    path = os.path.join(folder, "pairs.csv")
    opener = open if os.path.exists(path) else gzip.open
    path = path if os.path.exists(path) else path + ".gz"
    with opener(path, "rt", newline="") as f:
        return list(csv.DictReader(f))


def bench():
    return os.environ.get("RGBD_BENCH") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build",
                                                        "rgbd-bench")


def sequence_of(dataset):
    """A dataset's sequence: its name without the stride offset (_oN) the experiments append."""
    return re.sub(r"_o\d+$", "", dataset)


def floors(folder, sequences):
    """{sequence: `rgbd-bench floors`' entry (medians per method, floors per kind, its offsets' spread)} and the
    spreads' median and maximum per kind, for the sequences' stride offsets pooled (datasets from pairs.csv)."""
    datasets = {}
    for r in read_pairs(folder):
        if sequence_of(r["dataset"]) in sequences:
            datasets.setdefault(sequence_of(r["dataset"]), []).append(r["dataset"])
    command = [bench(), "floors", folder, "--kind", "depth=" + ",".join(DEPTH_ONLY), "--kind", "colour=" + ",".join(COLOUR)]
    for s in sequences:
        command += ["--sequence", f"{s}=" + ",".join(dict.fromkeys(datasets.get(s, [s])))]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{folder}: {done.stderr.strip() or 'rgbd-bench floors exited %d' % done.returncode}")
    out = json.loads(done.stdout)
    return {e["name"]: e for e in out["sequences"]}, out


def report(folder):
    named = {sequence_of(r["dataset"]) for r in read_pairs(folder)}
    sequences = sorted({s for s in named if s.startswith("synthetic_")}, key=lambda s: (s != "synthetic_base", s))
    if REAL not in named or "synthetic_base" not in sequences:
        sys.exit(f"{folder}: pairs.csv lacks the real tune sequence '{REAL}' or 'synthetic_base'")
    by, spreads = floors(folder, [REAL] + sequences)
    real_depth, real_colour = by[REAL]["floors"]["depth"], by[REAL]["floors"]["colour"]
    base_depth, base_colour = by["synthetic_base"]["floors"]["depth"], by["synthetic_base"]["floors"]["colour"]
    methods = DEPTH_ONLY + COLOUR
    rows, adopted = [], []
    for s in [REAL] + sequences:
        d, c = by[s]["floors"]["depth"], by[s]["floors"]["colour"]
        verdict = ""
        if s.startswith("synthetic_") and s != "synthetic_base":
            nearer = abs(base_depth - real_depth) - abs(d - real_depth)
            away = abs(c - real_colour) - abs(base_colour - real_colour)
            ok = nearer >= MARGIN and away <= MARGIN
            moved = f"depth floor {nearer:+.3f} nearer, colour {away:+.3f} farther"
            if s == "synthetic_all":  # every effect at once: for scale, not a candidate
                verdict = f"every effect together ({moved})"
            else:
                verdict = f"{'adopted' if ok else 'not adopted'} ({moved})"
                if ok:
                    adopted.append(s.replace("synthetic_", ""))
        spread = by[s]["spread"]["depth"]
        rows.append([f"`{s}`"] + [f"{by[s]['medians'][m]:.3f}" for m in methods] + [f"{d:.3f}", f"{spread:.3f}", f"{c:.3f}", verdict])
    most, middle = spreads["spread_max"]["depth"], spreads["spread_median"]["depth"]
    text = ["# The synthetic Kinect's new effects on the tune split\n",
            f"Written by `scripts/kinect_effects_tuning.py` from `{folder}/pairs.csv` (the rule and each effect's "
            "magnitude: experiments/tuning/kinect_depth_effects.yaml, fixed before the run). Median per-pair rotation "
            "error [deg], the two stride-5 offsets of each sequence pooled; the floor of a kind is the mean of its "
            f"two methods' medians; adopted: the depth-only floor at least {MARGIN} deg nearer the real one, the colour "
            f"floor no more than {MARGIN} deg farther.\n",
            "\n".join(markdown.table(["sequence"] + list(methods) + ["depth-only floor", "its offsets differ by", "colour floor", "rule"],
                                     "l" + "r" * (len(methods) + 3) + "l", rows)),
            f"\nReal depth-only floor {real_depth:.3f} deg against {base_depth:.3f} on the synthetic sequence before the "
            f"effects ({real_depth / base_depth:.2f}x); colour {real_colour:.3f} against {base_colour:.3f}. Adopted: "
            f"{', '.join(adopted) if adopted else 'none'}. A point rule: on one sequence the depth-only floors of its "
            f"two offsets differ by up to {most:.3f} deg (median {middle:.3f}), "
            f"{'more' if most > MARGIN else 'less'} than the {MARGIN} deg margin.\n"]
    write_atomic(os.path.join(folder, "effects.md"), "\n".join(text))
    return adopted


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        sys.exit(__doc__)
    if not os.path.isdir(sys.argv[1]):
        sys.exit(f"{sys.argv[1]}: no such results folder")
    print("adopted:", ", ".join(report(sys.argv[1])) or "none")
