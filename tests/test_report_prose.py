#!/usr/bin/env python3
"""The reproduction report's prose carries no measured number of its own: every figure in the text that
scripts/reproduction_report.py writes comes from a results file or the claims registry, never from a
literal in the generator. This scans the generator's string literals (f-string text included) for
numbers with a unit or a comparison word, allowing what names things rather than measures them (paper
numbers, figure, table, section and equation numbers, "95%" intervals, thread and core counts of the
protocol); a planted literal must be caught. Prints PASS."""
import ast
import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATOR = os.path.join(REPO, "scripts", "reproduction_report.py")

# A number followed by a unit of measurement, or "N of M", or a multiplier: what a measurement looks like.
MEASURED = re.compile(r"(?<![\w.#-])\d+(?:\.\d+)?\s*(?:cm|mm|ms|m\b|s\b|%|x\b|deg|°|frames? localised|of \d+)")
# What names a thing: paper/figure/table/section/equation numbers, the 95% of an interval, the protocol's
# own settings (every 5th frame, 2..40 frames, 1 and 2 threads, 8 cores of the paper's CPU, a 7 m room).
ALLOWED = re.compile(r"95%|\b(?:paper|Paper|Fig\.|Figs|Table|sec\.|eq\.?|eqs)\s*\d|every \d+(?:th|st|nd|rd)|"
                     r"\d+\.\.\d+ frames|\d+ threads?|\d+[- ]cores?|\d+(?:\.\d+)? x \d+(?:\.\d+)? m|\d+(?:\.\d+)? m high|\d+ m x \d+ m|\d+ m and a \d+ m|"
                     r"\d+ m walls|\d+ (?:cm|m) (?:voxels?|grid|leaf)|stride[- ]\d+|\d+ seeded")


def literals(source):
    """(line, text) of every string constant, the literal parts of f-strings included, minus docstrings."""
    tree = ast.parse(source)
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef)) and n.body
            and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs:
            yield node.lineno, node.value


def offences(source):
    found = []
    for line, text in literals(source):
        masked = ALLOWED.sub("", text)
        for m in MEASURED.finditer(masked):
            found.append((line, m.group(0), text[:80]))
    return found


text = open(GENERATOR).read()
bad = offences(text)
planted = offences('rep.add("**Where and why it differs.** Our ATE is 3.7 cm, the paper\'s 1.2 cm.\\n")\n')
failed = False
for line, what, ctx in bad:
    print(f"FAIL: {GENERATOR}:{line}: '{what}' in prose literal: {ctx!r}")
    failed = True
if len(planted) != 2:
    print(f"FAIL: the planted literals were not both caught: {planted}")
    failed = True
print("FAIL" if failed else "PASS")
sys.exit(1 if failed else 0)
