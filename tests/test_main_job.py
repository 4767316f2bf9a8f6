#!/usr/bin/env python3
"""The main job at its quick profile: experiments/default.yaml's every method runs, the report
and the plots are written, and the leaderboard's ATE of each method equals runs.csv's. Prints PASS.
usage: test_main_job.py BENCH REPO SCRATCH"""
import csv
import os
import re
import shutil
import subprocess
import sys


def main(bench, repo, scratch):
    out = os.path.join(scratch, "main_job_quick")
    shutil.rmtree(out, ignore_errors=True)
    cfg = os.path.join(repo, "experiments", "default.yaml")
    run = subprocess.run([bench, "run", cfg, "--quick", "--output", out, "--quiet", "--force"], cwd=repo)
    assert run.returncode in (0, 2), f"run exited {run.returncode}"
    assert subprocess.run([bench, "report", out], cwd=repo).returncode == 0
    board = subprocess.run([bench, "leaderboard", out], cwd=repo, capture_output=True, text=True)
    assert board.returncode == 0, board.stderr
    print(board.stdout)
    assert os.path.exists(os.path.join(out, "report.md"))
    # The review page beside it: the leaderboard (one row per method) and the tables' script, no 3D panel
    # (the default experiment fuses no maps).
    page = open(os.path.join(out, "report.html")).read()
    methods = re.findall(r"^\s*- method: (\w+)", open(cfg).read(), re.M)
    assert page.count("<tr data-method=") == len(methods), "page rows"
    assert 'id="rgbd-review-manifest"' not in page and "it holds no meshes" in page
    for plot in ("trajectory_synthetic_handheld", "ate_time_synthetic_handheld", "pair_error_synthetic_handheld",
                 "stage_times_synthetic_handheld", "speedup_threads"):
        assert os.path.exists(os.path.join(out, "plots", plot + ".png")), plot
    configured = re.findall(r"^\s*- method: (\w+)", open(cfg).read(), re.M)
    assert len(configured) >= 8, configured
    runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
    for threads in ("1", "2"):
        assert sorted(r["method"] for r in runs if r["threads"] == threads) == sorted(configured), threads
    # Rows only: not the footnotes under the table ("* ...") nor the report's and the page's paths.
    rows = [l for l in board.stdout.splitlines()[1:] if l.strip() and not l.startswith(("report:", "page:", "*"))]
    lines = {l.split()[0]: l for l in rows}
    assert sorted(lines) == sorted(configured), lines.keys()
    for r in runs:
        if r["threads"] != "1":
            continue
        ate = float(r["ate_rmse_m"]) * 100 if r["ate_rmse_m"] else None
        shown = lines[r["method"]].split()[2]
        if ate is None:
            assert shown == "–", (r["method"], shown)
        else:
            assert shown == f"{ate:.2f}", (r["method"], shown, ate)
    ates = [float(l.split()[2]) for l in lines.values() if l.split()[2] != "–"]
    order = [float(l.split()[2]) for l in rows if l.split()[2:3] != ["–"]]
    assert order == sorted(ates), "sorted by ATE"
    assert "report: " + os.path.join(out, "report.md") in board.stdout
    assert board.stdout.rstrip().endswith("page: " + os.path.join(out, "report.html"))
    # Columns sized to their content: no cell runs into the next (issue 54's "1.11x (...)heap 68.6").
    header = board.stdout.splitlines()[0]
    assert "  memory [MiB]" in header and "  speedup" in header, header
    for l in rows:
        assert re.search(r"\S  +(heap|–)", l), l
    # The paired comparison of two of them on the same pairs.
    cmp = subprocess.run([bench, "compare", out, "sift_projection", "harris_surf_constrained"], cwd=repo,
                         capture_output=True, text=True)
    assert cmp.returncode == 0, cmp.stderr
    md = open(os.path.join(out, "compare_sift_projection_vs_harris_surf_constrained.md")).read()
    assert "| synthetic_handheld | translation [cm] | 3 |" in md, md
    assert "synthetic_handheld: " in md and ("lower than" in md or "no difference" in md or "too few" in md), md
    print("PASS")


if __name__ == "__main__":
    main(*sys.argv[1:4])
