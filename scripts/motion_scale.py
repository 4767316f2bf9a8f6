#!/usr/bin/env python3
"""Motion scale of an estimated trajectory against the ground truth (issue 24, finding 5: slow drift).

Over windows of `--window` seconds (default 1 s, the RPE's interval), the estimated relative motion is
projected on the true one: sum(t_est . t_true / |t_true|) / sum(|t_true|) for the translation, the same
with rotation vectors for the rotation. 1.0: the motion is neither shrunk nor stretched; 0.94: the method
recovers 94% of the motion, a bias that chains into drift while the per-frame error stays small.
Stamps are associated as the TUM tools do (nearest ground-truth stamp within 0.02 s).

usage: /usr/bin/python3 scripts/motion_scale.py ESTIMATED.txt GROUNDTRUTH.txt [--window S] [--step K]
"""
import argparse
import sys

import numpy as np
from scipy.spatial.transform import Rotation


def read_tum(path):
    poses = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()[:8]]
            T = np.eye(4)
            T[:3, :3] = Rotation.from_quat(v[4:8]).as_matrix()
            T[:3, 3] = v[1:4]
            poses[v[0]] = T
    return poses


def motion_scale(est, gt, window=1.0, step=5, max_dt=0.02):
    """(translation ratio, rotation ratio, windows) over windows of `window` s, every `step`-th frame."""
    gt_stamps = np.array(sorted(gt))
    stamps = sorted(est)

    def truth(t):
        i = int(np.argmin(np.abs(gt_stamps - t)))
        return gt[gt_stamps[i]] if abs(gt_stamps[i] - t) <= max_dt else None

    t_proj = t_len = r_proj = r_len = 0.0
    windows = 0
    for i in range(0, len(stamps), step):
        j = next((k for k in range(i + 1, len(stamps)) if stamps[k] - stamps[i] >= window), None)
        if j is None:
            break
        ga, gb = truth(stamps[i]), truth(stamps[j])
        if ga is None or gb is None:
            continue
        e = np.linalg.inv(est[stamps[i]]) @ est[stamps[j]]
        g = np.linalg.inv(ga) @ gb
        tg, wg = g[:3, 3], Rotation.from_matrix(g[:3, :3]).as_rotvec()
        if np.linalg.norm(tg) > 1e-9:
            t_proj += e[:3, 3] @ tg / np.linalg.norm(tg)
            t_len += np.linalg.norm(tg)
        if np.linalg.norm(wg) > 1e-9:
            r_proj += Rotation.from_matrix(e[:3, :3]).as_rotvec() @ wg / np.linalg.norm(wg)
            r_len += np.linalg.norm(wg)
        windows += 1
    nan = float("nan")
    return (t_proj / t_len if t_len else nan, r_proj / r_len if r_len else nan, windows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("estimated")
    ap.add_argument("groundtruth")
    ap.add_argument("--window", type=float, default=1.0)
    ap.add_argument("--step", type=int, default=5)
    a = ap.parse_args()
    t, r, n = motion_scale(read_tum(a.estimated), read_tum(a.groundtruth), a.window, a.step)
    print(f"motion scale over {n} windows of {a.window:g} s: translation {t:.3f}, rotation {r:.3f}")
    return 0 if n else 1


if __name__ == "__main__":
    sys.exit(main())
