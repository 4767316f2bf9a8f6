"""Two results folders hold the same runs.csv, pairs.csv and frames.csv apart from what is measured
(times, memory, the machine): rows in the same order, every column the results schema declares the same
on any machine equal. Which columns those are comes from the schema itself (`rgbd-bench schema --json`,
its `deterministic` flag; a family such as `ms.NAME` covers every column that starts with `ms.`), never
from the columns' names. A column the schema does not declare is compared too. Exit 1 with the
first difference. Used by resume_after_kill.sh (interrupted vs whole run) and slurm_array.sh (Slurm
array vs local run).
Usage: compare_tables.py RGBD_BENCH DIR_A DIR_B"""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from schema_columns import is_measured, measured_columns  # noqa: E402

bench, dir_a, dir_b = sys.argv[1:4]
for name in ("runs.csv", "pairs.csv", "frames.csv"):
    measured = measured_columns(bench, name)
    a = list(csv.DictReader(open(f"{dir_a}/{name}")))
    b = list(csv.DictReader(open(f"{dir_b}/{name}")))
    if len(a) != len(b):
        sys.exit(f"{name}: {len(a)} vs {len(b)} rows")
    for i, (ra, rb) in enumerate(zip(a, b)):
        for k in ra:
            if not is_measured(k, measured) and ra[k] != rb.get(k):
                sys.exit(f"{name} row {i} column {k}: {ra[k]!r} vs {rb.get(k)!r}")
print("tables identical apart from the schema's measurements")
