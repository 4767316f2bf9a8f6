#!/usr/bin/env python3
"""docs/architecture.md's layer table names the targets that tests/layering/check_layers.py ranks, grouped
and ordered as that check ranks them (one list, not two that drift apart). Prints PASS."""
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
        documented.append(set(re.findall(r"`([^`]+)`", cells[1])))
ranks = sorted(set(check_layers.RANK.values()))
checked = [{t for t, r in check_layers.RANK.items() if r == rank} for rank in ranks]
if documented != checked:
    print("FAIL: docs/architecture.md lists", documented, "but check_layers.py ranks", checked)
    sys.exit(1)
print("PASS")
