#!/usr/bin/env python3
"""scripts/kinect_effects_tuning.py applies the Kinect effects' tune-split rule as declared: on planted per-pair errors,
an effect that brings the depth-only floor nearer the real one by the margin is adopted, one that falls short
of the margin is not, one that drags the colour floor away is not, and `all` is never a candidate. Prints PASS."""
import csv
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import kinect_effects_tuning as k  # noqa: E402

# (sequence, depth-only methods' error, colour methods' error) [deg]; the real floors are 1.0 and 0.6.
PLANTED = [("fr1_xyz_tune", 1.0, 0.6), ("synthetic_base", 0.3, 0.4), ("synthetic_good", 0.5, 0.45),
           ("synthetic_short", 0.34, 0.4), ("synthetic_colour_off", 0.6, 0.1), ("synthetic_all", 0.9, 0.6)]

with tempfile.TemporaryDirectory() as folder:
    with open(os.path.join(folder, "pairs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "dataset", "repeat", "target_stamp", "rot_err_deg", "trans_err_cm", "gt_ok"])
        for sequence, depth, colour in PLANTED:
            for offset in ("o0", "o2"):
                for m in k.DEPTH_ONLY + k.COLOUR:
                    error = depth if m in k.DEPTH_ONLY else colour
                    for i, spread in enumerate((-0.01, 0.0, 0.01)):  # a median of error
                        w.writerow([m, f"{sequence}_{offset}", "0", 1.0 + i, error + spread, 1.0, "1"])
                w.writerow([k.DEPTH_ONLY[0], f"{sequence}_{offset}", "0", 4.0, "", "", "0"])  # no ground truth: not counted
    adopted = k.report(folder)
    text = open(os.path.join(folder, "effects.md")).read()
ok = adopted == ["good"]
ok &= "every effect together" in text and "Adopted: good." in text
ok &= "not adopted (depth floor +0.040 nearer" in text  # synthetic_short: 0.04 < 0.05
ok &= "not adopted (depth floor +0.300 nearer, colour +0.300 farther)" in text  # synthetic_colour_off
print("PASS" if ok else f"FAIL: adopted {adopted}\n{text}")
