"""Which columns of a results table are measurements (times, memory, the machine) and which repeat
exactly for the same config, as the results schema itself declares them (`rgbd-bench schema --json`, its
`deterministic` flag), never guessed from column names. Used by scripts/diff_runs.py and
tests/compare_tables.py."""
import json
import subprocess
import sys


def measured_columns(bench, table):
    """(names, prefixes) of TABLE's (runs.csv, pairs.csv, frames.csv) measurement columns: exact names, and
    the prefixes of measurement families such as `ms.NAME`. Exits with one line if the binary cannot say."""
    try:
        out = subprocess.run([bench, "schema", "--json"], capture_output=True, text=True, check=True).stdout
        schema = json.loads(out)
    except (OSError, subprocess.CalledProcessError, ValueError) as e:
        sys.exit(f"{bench} schema --json: {e} (build rgbd-bench first, or pass its path)")
    found = [t for t in schema["tables"] if t["file"] == table]
    if not found:
        sys.exit(f"the results schema of {bench} declares no table {table}")
    names, prefixes = set(), []
    for c in found[0]["columns"]:
        if not c["deterministic"]:
            if c["family"]:
                prefixes.append(c["name"].split(".")[0] + ".")
            else:
                names.add(c["name"])
    return names, tuple(prefixes)


def is_measured(column, measured):
    names, prefixes = measured
    return column in names or column.startswith(prefixes)
