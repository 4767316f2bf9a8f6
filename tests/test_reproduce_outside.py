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

# A step's one-thread analyses run side by side where it has the machine (width 2): the first of two waits for a
# file the second writes, which it sees only when they run at once; one at a time (width 1), it does not. The log
# keeps each command's lines together, in order; the first failing command is returned with its exit code.
with tempfile.TemporaryDirectory() as tmp:
    flag = os.path.join(tmp, "flag")
    wait = [sys.executable, "-c", "import os, sys, time; [time.sleep(0.1) for _ in range(30) if not os.path.exists("
            "sys.argv[1])]; print('saw' if os.path.exists(sys.argv[1]) else 'missing')", flag]
    write = [sys.executable, "-c", "import sys; open(sys.argv[1], 'w').close(); print('wrote')", flag]
    for width, seen in ((2, "saw"), (1, "missing")):
        if os.path.exists(flag):
            os.remove(flag)
        with tempfile.TemporaryFile("w+") as log:
            assert reproduce.run_commands([(wait, (0,)), (write, (0,))], log, width, side_by_side=("-c",)) is None
            log.seek(0)
            text = log.read().splitlines()
        assert len(text) == 4 and text[0].startswith("$ ") and text[2].startswith("$ "), text
        assert [text[1], text[3]] == [seen, "wrote"], text
    fail = [sys.executable, "-c", "import sys; sys.exit(3)"]
    with tempfile.TemporaryFile("w+") as log:
        assert reproduce.run_commands([(write, (0,)), (fail, (0,)), (write, (0,))], log, 2, ("-c",)) == (fail, 3)
print("PASS")
