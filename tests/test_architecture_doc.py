#!/usr/bin/env python3
"""docs/architecture.md's layer table is tests/layering/check_layers.py's own list: one row per target, with
its rank and its folder, in the check's order (one list, not two that drift apart). Prints PASS."""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "layering"))
import check_layers  # noqa: E402

with open(os.path.join(HERE, "..", "docs", "architecture.md")) as f:
    text = f.read()
section = text.split("## Layers, bottom to top", 1)[1].split("\n## ", 1)[0]
documented = []
for line in section.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) >= 3 and re.fullmatch(r"-?\d+", cells[0]):
        documented.append((int(cells[0]), cells[2].strip("`"), cells[1].strip("`")))
if documented != check_layers.LAYERS:
    print("FAIL: docs/architecture.md lists", documented, "but check_layers.py has", check_layers.LAYERS)
    sys.exit(1)
print("PASS")
