#!/usr/bin/env python3
"""scripts/motion_scale.py on a hand-made case: every relative motion of the estimate shrunk to 90% of
the truth's (translation and rotation vector) gives 0.900 for both; the truth itself gives 1.000."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from motion_scale import matrix_to_rotvec, motion_scale, rotvec_to_matrix  # noqa: E402


def main():
    gt, est = {}, {}
    G, E = np.eye(4), np.eye(4)
    for k in range(120):  # 4 s at 30 Hz, moving and turning
        t = k / 30.0
        gt[t], est[t] = G.copy(), E.copy()
        step = np.eye(4)
        step[:3, :3] = rotvec_to_matrix([0.004, 0.01 * np.cos(t), 0.002])
        step[:3, 3] = [0.01, 0.003 * np.sin(t), 0.002]
        shrunk = np.eye(4)
        shrunk[:3, :3] = rotvec_to_matrix(0.9 * matrix_to_rotvec(step[:3, :3]))
        shrunk[:3, 3] = 0.9 * step[:3, 3]
        G, E = G @ step, E @ shrunk
    w = np.array([0.3, -0.2, 0.5])
    assert np.allclose(matrix_to_rotvec(rotvec_to_matrix(w)), w, atol=1e-12)
    t_same, r_same, n = motion_scale(gt, gt)
    assert n > 10 and abs(t_same - 1) < 1e-12 and abs(r_same - 1) < 1e-12, (t_same, r_same, n)
    t, r, _ = motion_scale(est, gt)
    # Chained shrunk steps are not exactly a shrunk window motion (rotation and translation interact),
    # so 0.9 holds to a few parts in a thousand.
    assert abs(t - 0.9) < 0.005 and abs(r - 0.9) < 0.005, (t, r)
    print(f"motion_scale: truth {t_same:.3f} / {r_same:.3f}, shrunk {t:.3f} / {r:.3f}: ok")


if __name__ == "__main__":
    main()
