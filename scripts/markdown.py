"""The one writer of the Markdown tables that the scripts write (table scripts, tuning report, reproduction
report, speed comparison): a header row, an alignment rule and the rows, as lines.

  table(["method", "ATE [cm]"], "lr", [["icp", "1.20"]])
  -> ["| method | ATE [cm] |", "|---|---:|", "| icp | 1.20 |"]

`aligns` has one letter per column: l (left, the Markdown default) or r (right, for numbers).
"""


def row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def rule(aligns):
    if any(a not in "lr" for a in aligns):
        raise ValueError(f"alignment letters are l or r, not {aligns!r}")
    return "|" + "".join("---:|" if a == "r" else "---|" for a in aligns)


def table(header, aligns, rows):
    if len(aligns) != len(header):
        raise ValueError(f"{len(header)} columns but {len(aligns)} alignments")
    rows = [list(r) for r in rows]
    for r in rows:
        if len(r) != len(header):
            raise ValueError(f"a row of {len(r)} cells in a table of {len(header)} columns: {r!r}")
    return [row(header), rule(aligns)] + [row(r) for r in rows]
