"""Two results folders hold the same runs.csv, pairs.csv and frames.csv apart from what is measured
(times, memory): rows in the same order, every other column equal. Exit 1 with the first difference.
Used by resume_after_kill.sh (interrupted vs whole run) and slurm_array.sh (Slurm array vs local run).
Usage: compare_tables.py DIR_A DIR_B"""
import csv
import re
import sys

TIMING = re.compile(r"(^|[._])ms([._]|$)|_s$|rss|per_s|_mib$|^child_processes$")

for name in ("runs.csv", "pairs.csv", "frames.csv"):
    a = list(csv.DictReader(open(f"{sys.argv[1]}/{name}")))
    b = list(csv.DictReader(open(f"{sys.argv[2]}/{name}")))
    if len(a) != len(b):
        sys.exit(f"{name}: {len(a)} vs {len(b)} rows")
    for i, (ra, rb) in enumerate(zip(a, b)):
        for k in ra:
            if not TIMING.search(k) and ra[k] != rb.get(k):
                sys.exit(f"{name} row {i} column {k}: {ra[k]!r} vs {rb.get(k)!r}")
print("tables identical apart from timings")
