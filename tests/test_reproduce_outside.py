#!/usr/bin/env python3
"""scripts/reproduce.py's time outside cells: a step's cells are runs.csv's total_s summed (pairwise.csv's ms for a
pairwise step), the rest of its wall time is outside them, and the closing line gives the share of the whole.
Prints PASS."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
import reproduce  # noqa: E402

with tempfile.TemporaryDirectory() as tmp:
    os.makedirs(os.path.join(tmp, "a"))
    os.makedirs(os.path.join(tmp, "b"))
    with open(os.path.join(tmp, "a", "runs.csv"), "w") as f:
        f.write("method,total_s\nx,10.5\ny,4.5\nz,\n")
    with open(os.path.join(tmp, "b", "pairwise.csv"), "w") as f:
        f.write("method,ms\nx,1500\ny,500\n")
    assert reproduce.cells_seconds(os.path.join(tmp, "a")) == 15.0
    assert reproduce.cells_seconds(os.path.join(tmp, "b")) == 2.0
    assert reproduce.cells_seconds(os.path.join(tmp, "none")) is None
times = {"a": {"wall_s": "20.0", "cells_s": "15.0"}, "b": {"wall_s": "5.0", "cells_s": "2.0"},
         "c": {"wall_s": "9.0", "cells_s": ""}}
lines = reproduce.outside_cells(times, ["a", "b", "c"])
assert lines[0] == "    a: 20 s, cells 15 s, outside cells 5 s", lines
assert lines[1] == "    b: 5 s, cells 2 s, outside cells 3 s", lines
assert len(lines) == 3 and lines[2] == "  time outside cells: 8 s of 25 s (32.0%)", lines
print("PASS")
