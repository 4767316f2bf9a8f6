#!/usr/bin/env python3
"""Independent numpy re-implementation of the TUM benchmark metrics as docs/metrics.md states them
(associate.py, evaluate_ate.py, evaluate_rpe.py --fixed_delta). Prints the same lines as
`rgbd-bench evaluate GT EST`, so the C++ implementation (Eigen) can be checked digit for digit.
Usage: tum_metrics_reference.py GROUNDTRUTH ESTIMATE"""
import sys

import numpy


def read(path):
    """TUM file -> {stamp: [values]}; ',' and tabs are spaces; '#' lines skipped; NaN / zero-quaternion
    lines skipped (evaluate_rpe.py); a repeated stamp keeps the last line."""
    out = {}
    for raw in open(path).read().replace(",", " ").replace("\t", " ").split("\n"):
        if not raw or raw[0] == "#":
            continue
        v = [float(x) for x in raw.split(" ") if x.strip()]
        if len(v) < 8 or any(numpy.isnan(v)) or v[4:8] == [0, 0, 0, 0]:
            continue
        out[v[0]] = v[1:8]
    return out


def associate(first, second, max_difference=0.02, offset=0.0):
    cand = sorted((abs(a - (b + offset)), a, b) for a in first for b in second
                  if abs(a - (b + offset)) < max_difference)
    used_a, used_b, matches = set(), set(), []
    for _, a, b in cand:
        if a in used_a or b in used_b:
            continue
        used_a.add(a)
        used_b.add(b)
        matches.append((a, b))
    return sorted(matches)


def matrix(v):
    t, q = v[0:3], numpy.array(v[3:7], dtype=numpy.float64)
    n = numpy.dot(q, q)
    m = numpy.identity(4)
    m[0:3, 3] = t
    if n < 1e-12:
        return m
    x, y, z, w = q / numpy.sqrt(n)
    m[0:3, 0:3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                   [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                   [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return m


def closest(values, t):
    lo, hi, best, diff = 0, len(values), 0, abs(values[0] - t)
    while lo < hi:
        mid = (lo + hi) // 2
        if abs(values[mid] - t) < diff:
            diff, best = abs(values[mid] - t), mid
        if t == values[mid]:
            return mid
        if values[mid] > t:
            hi = mid
        else:
            lo = mid + 1
    return best


def stats(name, e, unit, scale=1.0):
    e = numpy.array(e)
    lines = [("rmse", numpy.sqrt(numpy.dot(e, e) / len(e))), ("mean", numpy.mean(e)), ("median", numpy.median(e)),
             ("std", numpy.std(e)), ("min", numpy.min(e)), ("max", numpy.max(e))]
    for key, value in lines:
        print("%s.%s %f %s" % (name, key, value * scale, unit))


def main(gt_path, est_path):
    gt, est = read(gt_path), read(est_path)
    matches = associate(gt, est)
    P = numpy.array([est[b][0:3] for a, b in matches]).T
    Q = numpy.array([gt[a][0:3] for a, b in matches]).T
    mp, mq = P.mean(1, keepdims=True), Q.mean(1, keepdims=True)
    U, _, Vh = numpy.linalg.svd(((P - mp) @ (Q - mq).T).T)
    S = numpy.identity(3)
    if numpy.linalg.det(U) * numpy.linalg.det(Vh) < 0:
        S[2, 2] = -1
    R = U @ S @ Vh
    err = numpy.sqrt(((R @ P + (mq - R @ mp) - Q) ** 2).sum(0))
    print("ate.pairs %d" % len(matches))
    stats("ate", err, "m")

    sg, se = sorted(gt), sorted(est)
    gt_max = 2 * numpy.median(numpy.diff(sg))
    for name, index in (("rpe_frame", list(range(len(se)))), ("rpe_second", se)):
        trans, rot = [], []
        for i in range(len(se)):
            j = closest(index, index[i] + 1.0)
            if j == len(se) - 1:
                continue
            gi, gj = closest(sg, se[i]), closest(sg, se[j])
            if abs(sg[gi] - se[i]) > gt_max or abs(sg[gj] - se[j]) > gt_max:
                continue
            pe = numpy.linalg.inv(matrix(est[se[i]])) @ matrix(est[se[j]])
            q = numpy.linalg.inv(matrix(gt[sg[gi]])) @ matrix(gt[sg[gj]])
            E = pe @ numpy.linalg.inv(q)
            trans.append(numpy.linalg.norm(E[0:3, 3]))
            rot.append(numpy.arccos(min(1, max(-1, (numpy.trace(E[0:3, 0:3]) - 1) / 2))))
        print("%s.pairs %d" % (name, len(trans)))
        stats(name + ".trans", trans, "m")
        stats(name + ".rot", rot, "deg", 180.0 / numpy.pi)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
