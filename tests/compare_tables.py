"""Two results folders hold the same runs.csv, pairs.csv and frames.csv apart from what is measured
(times, memory, the machine): rows in the same order, every column the results schema declares the same
on any machine equal. Which columns those are comes from the schema itself (`rgbd-bench schema --json`,
its `deterministic` flag; a family such as `ms.NAME` covers every column that starts with `ms.`), never
from the columns' names. A column the schema does not declare is compared too, and named. Exit 1 with the
first difference. Used by resume_after_kill.sh (interrupted vs whole run) and slurm_array.sh (Slurm
array vs local run).
Usage: compare_tables.py RGBD_BENCH DIR_A DIR_B"""
import csv
import json
import subprocess
import sys

bench, dir_a, dir_b = sys.argv[1:4]
schema = json.loads(subprocess.run([bench, "schema", "--json"], capture_output=True, text=True, check=True).stdout)


def measured(table):
    """(exact names, family prefixes) of the table's columns that are measurements, not repeatable values."""
    names, prefixes = set(), []
    for c in table["columns"]:
        if not c["deterministic"]:
            if c["family"]:
                prefixes.append(c["name"].split(".")[0] + ".")
            else:
                names.add(c["name"])
    return names, tuple(prefixes)


for table in schema["tables"]:
    name = table["file"]
    names, prefixes = measured(table)
    a = list(csv.DictReader(open(f"{dir_a}/{name}")))
    b = list(csv.DictReader(open(f"{dir_b}/{name}")))
    if len(a) != len(b):
        sys.exit(f"{name}: {len(a)} vs {len(b)} rows")
    for i, (ra, rb) in enumerate(zip(a, b)):
        for k in ra:
            if k not in names and not k.startswith(prefixes) and ra[k] != rb.get(k):
                sys.exit(f"{name} row {i} column {k}: {ra[k]!r} vs {rb.get(k)!r}")
print("tables identical apart from the schema's measurements")
