"""The one writer of the Markdown tables that the scripts write (table scripts, tuning report, reproduction
report, speed comparison): a header row, an alignment rule and the rows, as lines.

  table(["method", "ATE [cm]"], "lr", [["icp", "1.20"]])
  -> ["| method | ATE [cm] |", "|---|---:|", "| icp | 1.20 |"]

`aligns` has one letter per column: l (left, the Markdown default) or r (right, for numbers).

  marked(name, split, summary)   a name with the mark of its split as the harness prints it (summary.json's
                                 `split_marks`: tune, mixed); notes(splits, summary): their footnotes
"""
import json
import os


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


def summary(results):
    """A results folder's summary.json (the harness's numbers, marks and notes); {} when it has none."""
    path = os.path.join(results, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else {}


def marked(name, split, summary):
    """`name`, followed by the mark the harness gives its split (summary.json's `split_marks`)."""
    mark = summary.get("split_marks", {}).get(split)
    return f"{name} {mark}" if mark else name


def notes(splits, summary):
    """The footnotes of the marks a table used, tune first (summary.json's `split_notes`)."""
    return [summary["split_notes"][s] for s in ("tune", "mixed") if s in splits and s in summary.get("split_notes", {})]
