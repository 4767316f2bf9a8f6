#!/usr/bin/env python3
"""scripts/markdown.py, the scripts' one table writer: a known table line for line, and a row with the
wrong cell count or an unknown alignment refused. Prints PASS."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import markdown  # noqa: E402

checks = {
    "a known table": markdown.table(["method", "ATE [cm]", ""], "lrl", [["icp", "1.20", "**chosen**"], ["ndt", 3, ""]])
    == ["| method | ATE [cm] |  |", "|---|---:|---|", "| icp | 1.20 | **chosen** |", "| ndt | 3 |  |"],
}
for name, bad in {"a short row": lambda: markdown.table(["a", "b"], "ll", [["x"]]),
                  "an alignment per column": lambda: markdown.table(["a", "b"], "l", []),
                  "alignments l or r": lambda: markdown.table(["a"], "c", [])}.items():
    try:
        bad()
        checks[name + " is refused"] = False
    except ValueError:
        checks[name + " is refused"] = True
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
