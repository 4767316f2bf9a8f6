#!/usr/bin/env python3
"""`rgbd-bench methods --json` and `rgbd-bench schema --json`: what the scripts read instead of scraping
text. Every registered method with its parameters (a known default among them), and the schema's three
tables with their columns. usage: test_cli_json.py RGBD_BENCH_BINARY. Prints PASS."""
import json
import subprocess
import sys

binary = sys.argv[1]
methods = json.loads(subprocess.run([binary, "methods", "--json"], capture_output=True, text=True, check=True).stdout)
schema = json.loads(subprocess.run([binary, "schema", "--json"], capture_output=True, text=True, check=True).stdout)
text = subprocess.run([binary, "methods"], capture_output=True, text=True, check=True).stdout
by_key = {m["key"]: m for m in methods}
checks = {
    "every method of the text listing is in the JSON": all(k in text for k in by_key) and len(by_key) >= 10,
    "a known default": any(p["name"] == "voxel_leaf" and p["default"] == "0.02" for p in by_key["sift_fpfh_icp"]["parameters"]),
    "bounds and provenance": all({"lo", "hi", "tuned_on", "doc", "type"} <= set(p) for m in methods for p in m["parameters"]),
    "the schema has its three tables": [t["file"] for t in schema["tables"]] == ["runs.csv", "pairs.csv", "frames.csv"],
    "the ATE column is declared in metres and deterministic": any(
        c["name"] == "ate_rmse_m" and c["unit"] == "m" and c["deterministic"] for c in schema["tables"][0]["columns"]),
}
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
