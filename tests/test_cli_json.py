#!/usr/bin/env python3
"""`rgbd-bench methods --json`, `rgbd-bench schema --json`, `rgbd-bench plan --json` and `rgbd-bench stats`:
what the scripts read instead of scraping text, reading an experiment's YAML or computing a statistic of
their own. Every registered method with its parameters (a known default among them), the schema's five
tables with their columns, an experiment's expansion (a profile's threads, each dataset's split with the
mixed mark, the cells in run order), and the statistics protocol (one answer line per request line, a bad
request answered with its error and the next one still read).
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
requests = [{"statistic": "median", "values": [3, 1, 2, 4]},
            {"statistic": "statistic that does not exist"},
            {"statistic": "mean", "values": [0.1, 0.2, 0.3]},
            {"statistic": "mean_interval", "values": [0.0123, -0.004, 0.031, 0.0077, 0.019], "seed": 1},
            {"statistic": "wilson", "k": 0, "n": 0},
            {"statistic": "poisson", "events": 0, "exposure": 2.5},
            {"statistic": "rmse", "values": [3, 4]},
            {"statistic": "mean_interval", "values": [1, 2, 3], "seed": -1}]
answers = [json.loads(line) for line in subprocess.run(
    [binary, "stats"], input="\n".join(json.dumps(r) for r in requests) + "\nnot json\n", capture_output=True,
    text=True, check=True).stdout.splitlines()]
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
    "stats answers every line, in order": len(answers) == len(requests) + 1,
    "stats: the median of an even count": answers[0] == {"value": 2.5},
    "stats: an unknown statistic is an error line, not the end": "unknown statistic" in answers[1].get("error", "")
                                                                 and "value" in answers[2],
    "stats: the mean is correctly rounded (statistics.fmean's)": answers[2]["value"] == 0.19999999999999998,
    "stats: the bootstrap over units (random.Random(1).choices' resamples)":
        answers[3] == {"value": 0.0132, "lo": 0.00302, "hi": 0.023799999999999998, "units": 5},
    "stats: nothing to compute is null": answers[4] == {"value": None, "lo": None, "hi": None},
    "stats: Garwood's interval for no event starts at 0": answers[5]["lo"] == 0.0 and abs(answers[5]["hi"] - 1.4755517816) < 1e-9,
    "stats: the root mean square": answers[6] == {"value": 12.5 ** 0.5},
    "stats: a negative seed is refused, not wrapped into another seed": "seed must be a count" in answers[7].get("error", ""),
    "stats: a line that is not JSON is answered with an error": "error" in answers[8],
}
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
