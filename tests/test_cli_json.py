#!/usr/bin/env python3
"""`rgbd-bench methods --json`, `rgbd-bench schema --json` and `rgbd-bench plan --json`: what the scripts
read instead of scraping text or reading an experiment's YAML. Every registered method with its parameters (a
known default among them), the schema's five tables with their columns, an experiment's expansion (a
profile's threads, each dataset's split with the mixed mark, the cells in run order); and no statistic is
served to a script any more (`rgbd-bench stats` is gone: the harness writes its numbers into files).
usage: test_cli_json.py RGBD_BENCH_BINARY. Prints PASS."""
import json
import os
import subprocess
import sys

binary = sys.argv[1]
methods = json.loads(subprocess.run([binary, "methods", "--json"], capture_output=True, text=True, check=True).stdout)
schema = json.loads(subprocess.run([binary, "schema", "--json"], capture_output=True, text=True, check=True).stdout)
text = subprocess.run([binary, "methods"], capture_output=True, text=True, check=True).stdout
by_key = {m["key"]: m for m in methods}
repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
plan = json.loads(subprocess.run([binary, "plan", "experiments/paper000_table1.yaml", "--json"], cwd=repo,
                                 capture_output=True, text=True, check=True).stdout)
quick = json.loads(subprocess.run([binary, "plan", "experiments/paper000_table1.yaml", "--json", "--profile", "quick"],
                                  cwd=repo, capture_output=True, text=True, check=True).stdout)
split = {d["name"]: d["split"] for d in plan["datasets"]}
stats = subprocess.run([binary, "stats"], input="{}\n", capture_output=True, text=True)
checks = {
    "every method of the text listing is in the JSON": all(k in text for k in by_key) and len(by_key) >= 10,
    "a known default": any(p["name"] == "voxel_leaf" and p["default"] == "0.02" for p in by_key["sift_fpfh_icp"]["parameters"]),
    "bounds and provenance": all({"lo", "hi", "tuned_on", "doc", "type"} <= set(p) for m in methods for p in m["parameters"]),
    "the schema has its five tables": [t["file"] for t in schema["tables"]] == [
        "runs.csv", "pairs.csv", "frames.csv", "meshes/mesh_stats.csv", "meshes/mesher_comparison.csv"],
    "the ATE column is declared in metres and deterministic": any(
        c["name"] == "ate_rmse_m" and c["unit"] == "m" and c["deterministic"] for c in schema["tables"][0]["columns"]),
    "plan: the thread counts and the cells in run order": plan["threads"] == [1, 2] and [c["index"] for c in plan["cells"]]
        == list(range(len(plan["cells"]))) and len(plan["cells"]) == plan["repeats"] * len(plan["datasets"]) * 2,
    "plan: fr1/xyz's first 24 frames are tune, 40 frames reach into the test half": split.get("fr1_xyz_n24") == "tune"
        and split.get("fr1_xyz_n40") == "mixed",
    "plan: a profile keeps fewer datasets": 0 < len(quick["datasets"]) < len(plan["datasets"]) and "quick" in plan["profiles"],
    "no statistics server: `stats` is not a command": stats.returncode != 0,
}
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
