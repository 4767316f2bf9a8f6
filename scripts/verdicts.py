#!/usr/bin/env python3
"""The claims registry (paper/claims/NNN.yaml) and its three-valued decisions.

Every quantitative claim of a paper is registered with where the paper makes it, the quantity we measure
for it, the criterion with its source, and the test-split datasets it is judged on, before the runs that
judge it (paper/README.md, "Claims and decision rules", states the rules this file implements). Given our
measurement of a claim as an estimate with its 95% interval, `decide` says *holds*, *fails* or
*inconclusive*; `paper_verdict` aggregates one paper's claims by the one declared rule.

  python3 scripts/verdicts.py check            validates every registry file (also a CTest)
  python3 scripts/verdicts.py table NNN        the paper's claims as the report prints them, undecided
"""
import os
import sys

import yaml

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLAIMS_DIR = os.path.join(REPO, "paper", "claims")

HOLDS, FAILS, INCONCLUSIVE, UNTESTABLE, NOT_COUNTED = "holds", "fails", "inconclusive", "untestable", "not counted"
OPS = ("<", "<=", ">", ">=", "within")
# Rule U (paper/README.md): an accuracy claim needs at least this many independent units (seeds, or
# disjoint chunks of a recording), so that its interval is between units and not only within one sequence.
MIN_UNITS = 3


class Measured:
    """Our figure for one claim: estimate and 95% interval, the split it comes from, how many independent
    units it rests on, and where it was read (results file and column)."""

    def __init__(self, estimate, lo, hi, split, units, source):
        self.estimate, self.lo, self.hi, self.split, self.units, self.source = estimate, lo, hi, split, units, source


def decide(claim, measured):
    """(decision, reason) for one registered claim and our measurement of it (None: no data)."""
    if claim.get("untestable"):
        return UNTESTABLE, claim["untestable"]
    if measured is None:
        # Rule M: absent data makes a claim untestable, never failed.
        return UNTESTABLE, "no measurement in the results"
    if measured.split != "test":
        # Rule T: tune-split figures are shown (marked †) and never decide anything.
        return NOT_COUNTED, f"{measured.split} split: shown, not counted"
    kind = claim.get("kind", "accuracy")
    # Rule U: a figure averaged over units needs at least MIN_UNITS of them, whatever its kind; an accuracy
    # claim always rests on units. (A rate pooled over pairs or frames has units None and its own interval.)
    if (kind == "accuracy" or measured.units is not None) and (measured.units or 0) < MIN_UNITS:
        return INCONCLUSIVE, f"{measured.units or 0} independent unit(s), rule U needs {MIN_UNITS}"
    if measured.lo is None or measured.hi is None:
        return INCONCLUSIVE, "no interval"
    c = claim["criterion"]
    op, lo, hi = c["op"], measured.lo, measured.hi
    if op == "within":
        a, b = c["lower"], c["upper"]
        if a <= lo and hi <= b:
            return HOLDS, f"[{lo:.4g}, {hi:.4g}] inside [{a:g}, {b:g}]"
        if hi < a or lo > b:
            return FAILS, f"[{lo:.4g}, {hi:.4g}] outside [{a:g}, {b:g}]"
        return INCONCLUSIVE, f"[{lo:.4g}, {hi:.4g}] straddles a bound of [{a:g}, {b:g}]"
    v = c["value"]
    # Rule I: the whole interval on the paper's side holds, the whole interval on the other side fails,
    # an interval that touches or crosses the bound is inconclusive.
    below = {"<": hi < v, "<=": hi <= v}
    above = {">": lo > v, ">=": lo >= v}
    if op in below:
        if below[op]:
            return HOLDS, f"upper bound {hi:.4g} {op} {v:g}"
        if lo > v:
            return FAILS, f"lower bound {lo:.4g} > {v:g}"
    else:
        if above[op]:
            return HOLDS, f"lower bound {lo:.4g} {op} {v:g}"
        if hi < v:
            return FAILS, f"upper bound {hi:.4g} < {v:g}"
    return INCONCLUSIVE, f"[{lo:.4g}, {hi:.4g}] straddles {v:g}"


def paper_verdict(claims, decisions):
    """Rule V: *reproduced* when every testable central claim holds; *not reproduced* when a central claim
    fails; *reproduced in part* otherwise, naming the claims left inconclusive; *not testable here* when no
    central claim can be decided from test-split data. decisions: {claim id: (decision, reason)}."""
    central = [c["id"] for c in claims if c.get("central")]
    testable = [i for i in central if decisions[i][0] in (HOLDS, FAILS, INCONCLUSIVE)]
    if not testable:
        return "not testable here", "no central claim has test-split data"
    failed = [i for i in testable if decisions[i][0] == FAILS]
    if failed:
        return "not reproduced", "fails: " + ", ".join(failed)
    open_ = [i for i in testable if decisions[i][0] == INCONCLUSIVE]
    if open_:
        return "reproduced in part", "inconclusive: " + ", ".join(open_)
    return "reproduced", f"all {len(testable)} testable central claims hold"


def load(paper):
    with open(os.path.join(CLAIMS_DIR, f"{paper}.yaml")) as f:
        return yaml.safe_load(f)


def papers():
    return sorted(f[:-5] for f in os.listdir(CLAIMS_DIR) if f.endswith(".yaml"))


def test_split_datasets():
    """The dataset names a claim may be judged on: experiments/splits.yaml's test entries, named as the
    registry names them (a data folder, optionally with its frame range, or synthetic:<seeds>)."""
    with open(os.path.join(REPO, "experiments", "splits.yaml")) as f:
        splits = yaml.safe_load(f)
    names = set()
    for e in splits["test"]:
        if "data" in e:
            names.add(e["data"] + (f"[{e['frames']}]" if "frames" in e else ""))
        else:
            names.add(f"synthetic:{e['synthetic_seeds']}")
    return names


def validate(paper, registry, test_names):
    """Problems of one registry file, as sentences (empty: valid)."""
    problems = []
    for key in ("paper", "method", "claims"):
        if key not in registry:
            problems.append(f"{paper}: no '{key}'")
    ids = set()
    for c in registry.get("claims", []):
        cid = c.get("id", "?")
        if cid in ids:
            problems.append(f"{paper}/{cid}: id used twice")
        ids.add(cid)
        for key in ("where", "claim", "central"):
            if key not in c:
                problems.append(f"{paper}/{cid}: no '{key}'")
        if c.get("untestable"):
            continue
        for key in ("quantity", "criterion", "datasets"):
            if key not in c:
                problems.append(f"{paper}/{cid}: no '{key}' (or say why it is untestable)")
        crit = c.get("criterion", {})
        if crit.get("op") not in OPS:
            problems.append(f"{paper}/{cid}: criterion op must be one of {', '.join(OPS)}")
        need = ("lower", "upper") if crit.get("op") == "within" else ("value",)
        for key in need + ("source",):
            if key not in crit:
                problems.append(f"{paper}/{cid}: criterion has no '{key}'")
        for d in c.get("datasets", []):
            if d not in test_names:
                problems.append(f"{paper}/{cid}: dataset {d} is not on the test split (experiments/splits.yaml)")
    if not any(c.get("central") for c in registry.get("claims", [])):
        problems.append(f"{paper}: no central claim")
    return problems


def criterion_text(c):
    if c.get("untestable"):
        return "untestable here: " + c["untestable"]
    k = c["criterion"]
    unit = f" {k['unit']}" if k.get("unit") else ""
    bound = f"in [{k['lower']:g}, {k['upper']:g}]{unit}" if k["op"] == "within" else f"{k['op']} {k['value']:g}{unit}"
    return f"{c['quantity']} {bound} (source: {k['source']})"


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("check", "table"):
        sys.exit(__doc__)
    if sys.argv[1] == "check":
        names = test_split_datasets()
        problems = [p for n in papers() for p in validate(n, load(n), names)]
        for p in problems:
            print(p)
        count = sum(len(load(n)["claims"]) for n in papers())
        print(f"{len(papers())} registries, {count} claims, {len(problems)} problems")
        return 1 if problems else 0
    reg = load(sys.argv[2])
    for c in reg["claims"]:
        print(f"{c['id']} ({'central' if c.get('central') else 'secondary'}; {c['where']}): {criterion_text(c)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
