#!/usr/bin/env python3
"""scripts/trajectories.py diff: identical trajectories agree, a planted 1 mm shift or a 0.01 rad turn is
reported with its size, different stamps and a missing trajectory fail the diff. Prints PASS."""
import gzip
import math
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
import trajectories as t  # noqa: E402

A = "1.0 0 0 0 0 0 0 1\n2.0 0.1 0 0 0 0 0 1\n"
half = 0.005  # a rotation of 0.01 rad about z: quaternion (0, 0, sin 0.005, cos 0.005)
B = f"1.0 0 0 0 0 0 0 1\n2.0 0.101 0 0 0 0 {math.sin(half)!r} {math.cos(half)!r}\n"
checks = {}
dt, dr, problem = t.compare(t.read_tum(A), t.read_tum(B))
checks["the shift and the turn are measured"] = abs(dt - 0.001) < 1e-12 and abs(dr - 0.01) < 1e-12 and problem is None
checks["identical trajectories agree"] = t.compare(t.read_tum(A), t.read_tum(A))[:2] == (0.0, 0.0)
checks["other stamps are a problem"] = t.compare(t.read_tum(A), t.read_tum("1.0 0 0 0 0 0 0 1\n"))[2] is not None
with tempfile.TemporaryDirectory() as d:
    a, b = os.path.join(d, "a"), os.path.join(d, "b", "step", "trajectories")
    os.makedirs(os.path.join(a, "step"))
    os.makedirs(b)
    with gzip.open(os.path.join(a, "step", "m__d__t2_r0.txt.gz"), "wt") as f:
        f.write(A)
    with open(os.path.join(b, "m__d__t2_r0.txt"), "w") as f:
        f.write(A)
    diff = [sys.executable, os.path.join(REPO, "scripts", "trajectories.py"), "diff", a, os.path.join(d, "b")]
    checks["a baseline and a results folder with the same poses diff clean"] = subprocess.call(diff, stdout=subprocess.DEVNULL) == 0
    with open(os.path.join(b, "m__d__t2_r0.txt"), "w") as f:
        f.write(B)
    checks["a moved pose fails the diff"] = subprocess.call(diff, stdout=subprocess.DEVNULL) == 1
    os.remove(os.path.join(b, "m__d__t2_r0.txt"))
    checks["a missing trajectory fails the diff"] = subprocess.call(diff, stdout=subprocess.DEVNULL) == 1
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
