"""The two interval formulas the report scripts need for counts: a share's Wilson score interval, and the
interval of a difference of two shares built from two of them (Newcombe, Stat. Med. 1998, method 10).
The harness's own (C++) intervals are in harness/metrics/uncertainty.hpp; these serve the Python step
from runs to a claim (scripts/claim_measures.py) and the report's findings (scripts/claims.py)."""

Z95 = 1.959963984540054


def wilson(k, n, z=Z95):
    """(p, lo, hi): the share k / n and its 95% Wilson score interval; (None, None, None) when n is 0."""
    if n == 0:
        return None, None, None
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / d
    return p, max(0.0, c - h), min(1.0, c + h)


def rate_difference(k1, n1, k2, n2):
    """(difference, lo, hi) of k1 / n1 minus k2 / n2 with Newcombe's 95% interval (method 10, from the two
    Wilson intervals). It treats every counted item as independent; where items cluster (the matches of
    one image pair) the interval is, if anything, too narrow."""
    p1, l1, u1 = wilson(k1, n1)
    p2, l2, u2 = wilson(k2, n2)
    d = p1 - p2
    return d, d - ((p1 - l1) ** 2 + (u2 - p2) ** 2) ** 0.5, d + ((u1 - p1) ** 2 + (p2 - l2) ** 2) ** 0.5
