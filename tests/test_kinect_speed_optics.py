#!/usr/bin/env python3
"""scripts/kinect_speed_optics.py applies the declared speed and optics rules: on planted per-pair errors and
planted `rgbd-bench realism` tables, the speed whose stride-5 image motion lies nearest the real one is chosen
(also when it is not the default), the floors and the share of the gap are those planted, the blur with the lowest
mean |log ratio| wins and none wins when no sigma beats 0; a generated folder that is not one of the
experiment's sequences is refused. Prints PASS."""
import csv
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import kinect_speed_optics as kso  # noqa: E402
import kinect_effects_tuning as k  # noqa: E402

# sequence: (fps, blur, depth-only error, colour error [deg], stride-5 motion [px], the nine rows' ratio)
PLANTED = {"synthetic_base": (30, 0, 0.4, 0.45, 27.0, 1.2), "synthetic_fps24": (24, 0, 0.5, 0.5, 33.0, 1.2),
           "synthetic_fps21": (21, 0, 0.6, 0.55, 38.0, 1.2), "synthetic_blur0.5": (30, 0.5, 0.4, 0.5, 27.0, 1.1),
           "synthetic_blur0.8": (30, 0.8, 0.4, 0.5, 27.0, 0.7)}
REAL_MOTION, REAL_DEPTH, REAL_COLOUR = 27.3, 1.0, 0.6


def plant(folder, planted, real_motion):
    with open(os.path.join(folder, "pairs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "dataset", "repeat", "target_stamp", "rot_err_deg", "trans_err_cm", "gt_ok"])
        rows = [("fr1_xyz_tune", REAL_DEPTH, REAL_COLOUR)] + [(s, v[2], v[3]) for s, v in planted.items()]
        for sequence, depth, colour in rows:
            for offset in ("o0", "o2"):
                for m in k.DEPTH_ONLY + k.COLOUR:
                    w.writerow([m, f"{sequence}_{offset}", "0", 1.0, depth if m in k.DEPTH_ONLY else colour, 1.0, "1"])
    for sequence, (fps, blur, _, _, motion, ratio) in planted.items():
        data = os.path.join(folder, "data", sequence.replace("synthetic_", "gen_"))
        os.makedirs(data)
        extra = f" optical_blur_px={blur}" if blur else ""
        with open(os.path.join(data, "depth.txt"), "w") as f:
            f.write(f"# depth maps\n# synthetic: scene=desk-7x6.5 trajectory=desk fps={fps:g}{extra} generator=9\n")
        out = os.path.join(folder, "realism", sequence)
        os.makedirs(out)
        lines = ["| statistic | synthetic | real | ratio |", "|---|---:|---:|---:|",
                 f"| {kso.MOTION_ROW} | {motion} | {real_motion} | {motion / real_motion:.2f} |"]
        lines += [f"| {label} (planted) | {100 * ratio:.4f} | 100 | {ratio:.2f} |" for label in kso.SCORE_ROWS.values()]
        lines += ["", f"Print score: {abs(math.log(ratio)):.3f}, the mean |log(ratio)| over the 9 rows marked *."]
        lines += ["", "Where the depth lies: of the valid pixels, the fraction in each 0.5 m of depth. Histogram "
                  "intersection 0.900 (1 = identical).", "", "| depth [m] | synthetic | real |", "|---|---:|---:|",
                  "| 2.0-2.5 | 0.100 | 0.100 |", "| 2.5-3.0 | 0.050 | 0.020 |", "| >= 4.5 | 0.010 | 0.000 |"]
        with open(os.path.join(out, "realism.md"), "w") as f:
            f.write("\n".join(lines) + "\n")


checks = {}
with tempfile.TemporaryDirectory() as folder:
    plant(folder, PLANTED, REAL_MOTION)
    text = kso.report(folder, "unused: every realism.md is planted", False)
checks["the base speed, nearest the real motion, stays"] = "`synthetic_base`'s (27.0 px): the default path speed stays" in text
checks["the depth beyond 2.5 m: the bins from 2.5 m on, the last open one included"] = \
    "`synthetic_base`, 6.0% lies beyond 2.5 m against 2.0% on the tune half; histogram intersection 0.900" in text
checks["the floors and the gap's share are the planted ones"] = \
    "the depth-only floor moves +0.200 deg, 33% of the gap between the synthetic floor (0.400) and the real one (1.000)" in text
checks["the lowest score (0.5 px, |log 1.1|) wins over 0 (|log 1.2|) and 0.8 (|log 0.7|)"] = \
    "Scores: 0 px 0.182, 0.5 px 0.095, 0.8 px 0.357; the lowest is 0.5 px: the lens blur is adopted at 0.5 px" in text

faster = dict(PLANTED, synthetic_base=(30, 0, 0.4, 0.45, 27.0, 1.02))
faster["synthetic_fps21"] = (21, 0, 0.6, 0.55, 30.0, 1.2)  # the nearest motion now
with tempfile.TemporaryDirectory() as folder:
    plant(folder, faster, 31.0)
    text = kso.report(folder, "unused", False)
checks["a faster speed nearest the real motion is named"] = "the default path speed would change to synthetic_fps21" in text
checks["no sigma beats 0: the blur stays off"] = "the lens blur stays off" in text

with tempfile.TemporaryDirectory() as folder:
    plant(folder, PLANTED, REAL_MOTION)
    stray = os.path.join(folder, "data", "stray")
    os.makedirs(stray)
    with open(os.path.join(stray, "depth.txt"), "w") as f:
        f.write("# synthetic: fps=15 optical_blur_px=0.5\n")
    r = subprocess.run([sys.executable, os.path.join(HERE, "..", "scripts", "kinect_speed_optics.py"), folder],
                       capture_output=True, text=True)
checks["a folder of no planted sequence is refused"] = r.returncode != 0 and "not one of the experiment's sequences" in r.stderr

failed = [name for name, ok in checks.items() if not ok]
print("PASS" if not failed else "FAIL: " + "; ".join(failed) + "\n" + text)
