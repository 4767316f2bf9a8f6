#!/usr/bin/env python3
"""Motion scale of an estimated trajectory against the ground truth (slow drift).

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


def quat_to_matrix(qx, qy, qz, qw):
    """Unit quaternion (TUM order x y z w) to a rotation matrix."""
    q = np.array([qw, qx, qy, qz]) / np.linalg.norm([qw, qx, qy, qz])
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def rotvec_to_matrix(w):
    """Rodrigues' formula: axis-angle vector to a rotation matrix."""
    theta = np.linalg.norm(w)
    if theta < 1e-15:
        return np.eye(3)
    k = np.asarray(w) / theta
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K


def matrix_to_rotvec(R):
    """The rotation's axis-angle vector (angles below pi)."""
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0))
    if theta < 1e-12:
        return np.zeros(3)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return theta * v / (2 * np.sin(theta))


def read_tum(path):
    poses = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()[:8]]
            T = np.eye(4)
            T[:3, :3] = quat_to_matrix(*v[4:8])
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
        tg, wg = g[:3, 3], matrix_to_rotvec(g[:3, :3])
        if np.linalg.norm(tg) > 1e-9:
            t_proj += e[:3, 3] @ tg / np.linalg.norm(tg)
            t_len += np.linalg.norm(tg)
        if np.linalg.norm(wg) > 1e-9:
            r_proj += matrix_to_rotvec(e[:3, :3]) @ wg / np.linalg.norm(wg)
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
