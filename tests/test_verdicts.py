#!/usr/bin/env python3
"""scripts/verdicts.py: the three-valued decisions and the paper verdict rule (paper/README.md, "Claims
and decision rules"), fed numbers on each side of every registered criterion."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import verdicts as v  # noqa: E402

failures = []


def expect(what, got, want):
    if got != want:
        failures.append(f"{what}: got {got!r}, want {want!r}")


def m(lo, hi, split="test", units=5):
    return v.Measured((lo + hi) / 2, lo, hi, split, units, "fed")


below = {"criterion": {"op": "<=", "value": 5.0, "source": "t"}}
above = {"criterion": {"op": ">", "value": 1.0, "source": "t"}, "kind": "timing"}
band = {"criterion": {"op": "within", "lower": 0.4, "upper": 0.6, "source": "t"}, "kind": "rate"}
expect("<= holds", v.decide(below, m(3, 4.9))[0], v.HOLDS)
expect("<= fails", v.decide(below, m(5.1, 7))[0], v.FAILS)
expect("<= straddles", v.decide(below, m(4, 6))[0], v.INCONCLUSIVE)
expect("<= bound inside", v.decide(below, m(5.0, 5.0))[0], v.HOLDS)
expect("> holds", v.decide(above, m(1.2, 1.9))[0], v.HOLDS)
expect("> touches", v.decide(above, m(1.0, 1.9))[0], v.INCONCLUSIVE)
expect("> fails", v.decide(above, m(0.5, 0.9))[0], v.FAILS)
expect("within holds", v.decide(band, m(0.45, 0.55))[0], v.HOLDS)
expect("within fails", v.decide(band, m(0.65, 0.8))[0], v.FAILS)
expect("within straddles", v.decide(band, m(0.55, 0.7))[0], v.INCONCLUSIVE)
expect("tune split not counted", v.decide(below, m(8, 9, split="tune"))[0], v.NOT_COUNTED)
expect("missing data untestable", v.decide(below, None)[0], v.UNTESTABLE)
expect("two units inconclusive", v.decide(below, m(1, 2, units=2))[0], v.INCONCLUSIVE)
expect("a rate averaged over two units inconclusive", v.decide(band, m(0.45, 0.55, units=2))[0], v.INCONCLUSIVE)
expect("a rate pooled over pairs needs no units", v.decide(band, m(0.45, 0.55, units=None))[0], v.HOLDS)
expect("no interval inconclusive", v.decide(below, v.Measured(1, None, None, "test", 5, "fed"))[0], v.INCONCLUSIVE)


def on_side(c, wanted):
    """A measurement of registered claim c that decides `wanted`."""
    k = c["criterion"]
    if k["op"] == "within":
        a, b = k["lower"], k["upper"]
        return {v.HOLDS: m(a + 0.25 * (b - a), a + 0.75 * (b - a)), v.FAILS: m(b + 1, b + 2),
                v.INCONCLUSIVE: m(a + 0.5 * (b - a), b + 1)}[wanted]
    x = k["value"]
    low, high = m(x - 2, x - 1), m(x + 1, x + 2)
    if wanted == v.INCONCLUSIVE:
        return m(x - 1, x + 1)
    good_is_low = k["op"] in ("<", "<=")
    return (low if good_is_low else high) if wanted == v.HOLDS else (high if good_is_low else low)


# Each paper's verdict reaches each of its outcomes from fed numbers, and a failing tune-split figure
# changes none of them.
for paper in v.papers():
    reg = v.load(paper)
    claims = reg["claims"]
    testable = [c for c in claims if not c.get("untestable")]
    central = [c for c in testable if c.get("central")]
    if not central:
        failures.append(f"{paper}: no testable central claim")
        continue

    def verdict(choice):
        d = {c["id"]: v.decide(c, choice(c)) for c in claims}
        return v.paper_verdict(claims, d)[0]

    expect(f"{paper} all hold", verdict(lambda c: on_side(c, v.HOLDS) if not c.get("untestable") else None), "reproduced")
    first = central[0]["id"]
    expect(f"{paper} one central fails",
           verdict(lambda c: on_side(c, v.FAILS if c["id"] == first else v.HOLDS) if not c.get("untestable") else None),
           "not reproduced")
    expect(f"{paper} one central straddles",
           verdict(lambda c: on_side(c, v.INCONCLUSIVE if c["id"] == first else v.HOLDS) if not c.get("untestable") else None),
           "reproduced in part")

    def tune_fail(c):
        if c.get("untestable"):
            return None
        if c["id"] == first:
            bad = on_side(c, v.FAILS)
            return v.Measured(bad.estimate, bad.lo, bad.hi, "tune", 5, "fed")
        return on_side(c, v.HOLDS)
    # With the first central claim only on the tune split, the verdict rests on the others.
    expect(f"{paper} a failing tune figure decides nothing",
           verdict(tune_fail), "reproduced" if len(central) > 1 else "not testable here")
    expect(f"{paper} no data", verdict(lambda c: None), "not testable here")
    secondary = [c for c in testable if not c.get("central")]
    if secondary:
        sid = secondary[0]["id"]
        expect(f"{paper} a failing secondary claim leaves the verdict",
               verdict(lambda c: on_side(c, v.FAILS if c["id"] == sid else v.HOLDS) if not c.get("untestable") else None),
               "reproduced")

problems = [p for n in v.papers() for p in v.validate(n, v.load(n), v.test_split_datasets())]
failures += problems
bad = {"paper": "x", "method": "m", "claims": [{"id": "a", "where": "w", "claim": "c", "central": True, "quantity": "q",
                                                "criterion": {"op": "<", "value": 1}, "datasets": ["tum_fr1_xyz[0:120]"]}]}
found = v.validate("x", bad, v.test_split_datasets())
expect("a criterion without its source is refused", any("no 'source'" in p for p in found), True)
expect("a tune-split dataset is refused", any("not on the test split" in p for p in found), True)

for f in failures:
    print("FAIL:", f)
print("PASS" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
