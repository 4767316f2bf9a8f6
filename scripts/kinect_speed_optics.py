#!/usr/bin/env python3
"""Applies the two rules experiments/tuning/kinect_speed_optics.yaml declares before its run, on the tune split:

  speed   the default stays the fps whose median image motion per stride-5 pair (`rgbd-bench realism`) lies
          nearest the real tune half's; the rotation-error floors of each speed are reported beside it.
  optics  the smallest mean |log(synthetic / real)| over the nine keypoint and image rows of `rgbd-bench realism`
          (kinect_desk_print's score) wins; the lens blur is adopted only if a sigma beats 0.

Beside them, where the default sequence's valid depth lies against the tune half's (the share beyond 2.5 m and
the histogram intersection): a figure, no choice. Floors as scripts/kinect_effects_tuning.py asks the harness
for them (`rgbd-bench floors`: median per-pair rotation error, offsets pooled, the mean of a kind's two
methods). Each row's ratio and the print score (the mean |log ratio| over the nine rows) are
`rgbd-bench realism`'s own, read from its realism.md. The image statistics come from `rgbd-bench realism` of each synthetic sequence
against fr1/xyz frames 0-119, run here unless FOLDER/realism/<sequence>/realism.md exists (--force reruns it).

    scripts/kinect_speed_optics.py results/tuning/kinect_speed_optics [--real DIR] [--force]   # writes choices.md
"""
import argparse
import glob
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kinect_effects_tuning as effects  # noqa: E402
import markdown  # noqa: E402
from atomic import write_atomic  # noqa: E402

SPEEDS = {"synthetic_base": 30.0, "synthetic_fps24": 24.0, "synthetic_fps21": 21.0}
OPTICS = {"synthetic_base": 0.0, "synthetic_blur0.5": 0.5, "synthetic_blur0.8": 0.8}
DEPTH_BIN = re.compile(r"^(\d+\.\d)-(\d+\.\d)$|^>= (\d+\.\d)$")
PRINT_SCORE = re.compile(r"^Print score: (\d+\.\d+),")
DEPTH_INTERSECTION = re.compile(r"Where the depth lies.*Histogram intersection (\d\.\d+)")
FAR_M = 2.5  # the depth the realism comparison found over-represented on the synthetic desk
MOTION_ROW = "image motion between frames 5 apart (a stride-5 pair): median px"
SCORE_ROWS = {  # kinect_desk_print's nine rows, by the start of their label in realism.md
    "SIFT / frame": "SIFT keypoints / frame",
    "finest": "SIFT keypoints at the finest scale",
    "repeat distance": "same SIFT keypoint one frame later (ground truth): median descriptor distance",
    "repeat < delta": "same SIFT keypoint one frame later: fraction with distance < 100",
    "wrong matches": "SIFT matches below delta 100 to the next frame more than 4 px off",
    "SURF / frame": "SURF keypoints / frame",
    "Harris / frame": "Harris corners / frame",
    "mean gradient": "mean gradient",
    "flat noise": "colour noise, flat regions",
}


def generated(folder):
    """{sequence: its generated data folder}: each folder's depth.txt names the generator's settings, and of
    those the variants differ only in fps and optical_blur_px."""
    found = {}
    for d in sorted(glob.glob(os.path.join(folder, "data", "*"))):
        try:
            with open(os.path.join(d, "depth.txt")) as f:
                head = next((line for line in f if line.startswith("# synthetic:")), "")
        except OSError as e:
            sys.exit(f"{d}: not a generated sequence ({e.strerror}: depth.txt)")
        kv = dict(item.split("=", 1) for item in head.split()[2:] if "=" in item)
        fps, blur = float(kv.get("fps", "nan")), float(kv.get("optical_blur_px", "0"))
        name = ("synthetic_base" if fps == 30 and blur == 0 else f"synthetic_fps{fps:g}" if blur == 0
                else f"synthetic_blur{blur:g}" if fps == 30 else None)
        if name is None or name in found:
            sys.exit(f"{d}: not one of the experiment's sequences, or a second folder for one (fps {fps:g}, blur {blur:g})")
        found[name] = d
    return found


def realism_rows(folder, data, sequence, real, force):
    """{label: (synthetic, real)} from `rgbd-bench realism` of the sequence against the real tune half."""
    out = os.path.join(folder, "realism", sequence)
    md = os.path.join(out, "realism.md")
    if force or not os.path.exists(md):
        r = subprocess.run([effects.bench(), "realism", data[sequence], real, "--real-frames", "0:120",
                            "--output", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.exit(f"rgbd-bench realism of {sequence} against {real} failed: {r.stderr.strip()}")
    rows = {}
    with open(md) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            depth_bin = len(cells) == 3 and DEPTH_BIN.match(cells[0])  # "Where the depth lies": bin, syn, real
            if len(cells) == 4 or depth_bin:
                try:
                    ratio = float(cells[3]) if len(cells) == 4 else None
                    rows[("bin " if depth_bin else "") + cells[0]] = (float(cells[1]), float(cells[2]), ratio)
                except ValueError:
                    pass
            score = PRINT_SCORE.match(line)
            if score:
                rows["print score"] = (float(score.group(1)), None, None)
            hit = DEPTH_INTERSECTION.search(line)
            if hit:
                rows["depth intersection"] = (float(hit.group(1)), 1.0)
    return rows


def value(rows, label):
    hits = [v for k, v in rows.items() if k.startswith(label)]
    if len(hits) != 1:
        sys.exit(f"realism.md: {len(hits)} rows start with '{label}'")
    return hits[0]


def speed_section(stats, by):
    """`by`: the harness's floors per sequence (kinect_effects_tuning.floors)."""
    real_motion = value(stats["synthetic_base"], MOTION_ROW)[1]
    real_depth, real_colour = by[effects.REAL]["floors"]["depth"], by[effects.REAL]["floors"]["colour"]
    rows, gaps = [], {}
    for s, fps in SPEEDS.items():
        motion = value(stats[s], MOTION_ROW)[0]
        gaps[s] = abs(motion - real_motion)
        d, c = by[s]["floors"]["depth"], by[s]["floors"]["colour"]
        rows.append([f"`{s}`", f"{fps:g}", f"{motion:.1f}", f"{d:.3f}", f"{by[s]['spread']['depth']:.3f}", f"{c:.3f}"])
    rows.append([f"`{effects.REAL}`", "30", f"{real_motion:.1f}", f"{real_depth:.3f}",
                 f"{by[effects.REAL]['spread']['depth']:.3f}", f"{real_colour:.3f}"])
    chosen = min(gaps, key=gaps.get)
    base_d, fast = by["synthetic_base"]["floors"]["depth"], "synthetic_fps21"
    fast_d = by[fast]["floors"]["depth"]
    share = (fast_d - base_d) / (real_depth - base_d)
    return ["## Speed\n",
            "\n".join(markdown.table(["sequence", "fps", "image motion per stride-5 pair [px]", "depth-only floor [deg]",
                                      "its offsets differ by", "colour floor [deg]"], "lrrrrr", rows)),
            f"\nThe motion nearest the tune half's ({real_motion:.1f} px) is `{chosen}`'s "
            f"({value(stats[chosen], MOTION_ROW)[0]:.1f} px): the default path speed "
            f"{'stays' if chosen == 'synthetic_base' else 'would change to ' + chosen}. At {SPEEDS[fast]:g} fps, the "
            f"motion of the faster test half, the depth-only floor moves {fast_d - base_d:+.3f} deg, "
            f"{share:.0%} of the gap between the synthetic floor ({base_d:.3f}) and the real one ({real_depth:.3f}).\n"]


def depth_section(stats):
    """Where the valid depth lies, for the default sequence against the tune half: the share beyond FAR_M and
    the histogram intersection (`rgbd-bench realism`'s 0.5 m bins)."""
    base = stats["synthetic_base"]
    far = [v for k, v in base.items() if k.startswith("bin ") and float(re.findall(r"\d+\.\d", k)[0]) >= FAR_M]
    if not far or "depth intersection" not in base:
        sys.exit("realism.md of synthetic_base: no depth histogram")
    syn, real = sum(v[0] for v in far), sum(v[1] for v in far)
    return ["## Where the depth lies\n",
            f"Of the valid depth of `synthetic_base`, {syn:.1%} lies beyond {FAR_M:g} m against {real:.1%} on the tune "
            f"half; histogram intersection {base['depth intersection'][0]:.3f} (1 = identical). The test half and seed "
            "100 are not looked at here.\n"]


def optics_section(stats):
    names = list(SCORE_ROWS)
    rows, scores = [], {}
    for s, sigma in OPTICS.items():
        ratios = [value(stats[s], SCORE_ROWS[n])[2] for n in names]
        if "print score" not in stats[s]:
            sys.exit(f"{s}: its realism.md has no print score (made before rgbd-bench realism wrote one; rerun with --force)")
        scores[s] = stats[s]["print score"][0]
        rows.append([f"`{s}`", f"{sigma:g}", f"{scores[s]:.3f}"] + [f"{r:.2f}" for r in ratios])
    best = min(scores, key=scores.get)
    return ["## Optics\n",
            "Each row's ratios are synthetic over real (1 = as on the tune half); score = their mean |log|.\n",
            "\n".join(markdown.table(["sequence", "optical_blur_px", "score"] + names, "lrr" + "r" * len(names), rows)),
            "\nScores: " + ", ".join(f"{OPTICS[s]:g} px {scores[s]:.3f}" for s in OPTICS) + f"; the lowest is "
            f"{OPTICS[best]:g} px: the lens blur {'stays off' if OPTICS[best] == 0 else 'is adopted at %g px' % OPTICS[best]}.\n"]


def report(folder, real, force):
    needed = sorted(set(SPEEDS) | set(OPTICS))
    by, _ = effects.floors(folder, [effects.REAL] + needed)  # exits naming a method without pairs on a sequence
    data = generated(folder)
    absent = [s for s in needed if s not in data]
    if absent:
        sys.exit(f"{folder}/data: no generated sequence for " + ", ".join(absent))
    stats = {s: realism_rows(folder, data, s, real, force) for s in needed}
    text = ["# The desk path's speed and the lens blur on the tune split\n",
            f"Written by `scripts/kinect_speed_optics.py` from `{folder}/pairs.csv` and `rgbd-bench realism` of each "
            "sequence against fr1/xyz frames 0-119 (`realism/<sequence>/realism.md`); the rules: "
            "experiments/tuning/kinect_speed_optics.yaml, fixed before the run. Floors: the median per-pair rotation "
            "error, two stride-5 offsets pooled, the mean of two depth-only methods "
            f"({', '.join(effects.DEPTH_ONLY)}) and of two colour ones ({', '.join(effects.COLOUR)}).\n"]
    text += speed_section(stats, by) + depth_section(stats) + optics_section(stats)
    write_atomic(os.path.join(folder, "choices.md"), "\n".join(text))
    return "\n".join(text)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--real", default=os.path.join(os.environ.get("RGBD_BENCH_DATASETS", "../shared/datasets"), "tum_fr1_xyz"))
    ap.add_argument("--force", action="store_true")
    a = ap.parse_args()
    if not os.path.isdir(a.folder):
        sys.exit(f"{a.folder}: no such results folder")
    print(report(a.folder, a.real, a.force))
