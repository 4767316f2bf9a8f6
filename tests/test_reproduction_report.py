"""scripts/reproduce.py --report-only over a partial results root: the tables that are there are
included verbatim with their source named, the numbers quoted in the prose are the tables' numbers (read from
the files the tables are made from), and
every missing file is reported in the text instead of failing the report.
usage: /usr/bin/python3 tests/test_reproduction_report.py"""
import json
import os
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

with tempfile.TemporaryDirectory() as tmp:
    root = os.path.join(tmp, "results")
    t1 = os.path.join(root, "paper000_table1")
    os.makedirs(os.path.join(t1, "plots"))
    # summary.json as the harness writes it (the medians and the paired speedup), and the table the paper's
    # script makes from it: the prose must quote the same numbers as the table.
    cell = lambda threads, total: {"method": "sift_fpfh_icp", "dataset": "fr1_xyz_n40", "threads": threads,
                                   "measured": {"total_s": {"median": total}}}
    with open(os.path.join(t1, "summary.json"), "w") as f:
        json.dump({"cells": [cell(1, 7.0), cell(2, 3.5)],
                   "speedups": [{"method": "sift_fpfh_icp", "dataset": "fr1_xyz_n40", "threads": 2, "speedup": 1.826}]}, f)
    subprocess.check_call([sys.executable, os.path.join(REPO, "scripts", "paper000_table1.py"), t1],
                          stdout=subprocess.DEVNULL)
    open(os.path.join(t1, "plots", "fig7_speedup.png"), "wb").close()
    with open(os.path.join(root, "reproduce_times.csv"), "w") as f:
        f.write("step,results,wall_s,ok\npaper000_table1,%s,12.5,1\n" % t1)
    out = os.path.join(tmp, "paper", "REPRODUCTION.md")
    bench = ["--bench", os.environ["RGBD_BENCH"]] if os.environ.get("RGBD_BENCH") else []
    subprocess.check_call([sys.executable, os.path.join(REPO, "scripts", "reproduce.py"), "--report-only",
                           "--root", root, "--output", out] + bench, cwd=REPO)
    text = open(out).read()
    # The page beside it (issue 54), where this build's rgbd-bench is known: the same table, as HTML.
    page = re.sub(r"\s+", "", re.sub(r' align="\w+"', "", open(out[:-3] + ".html").read())) if bench else None
    checks = {
        "the table is included": "| 40 | 7.00 | 3.50 | 1.83 | 91.3 |" in text,
        "its source is named": "From `../results/paper000_table1/table1.md`" in text,
        "headings are demoted under the paper's": "#### fr1_xyz" in text,
        "the plot is linked relative to the report": "](../results/paper000_table1/plots/fig7_speedup.png)" in text,
        "the prose quotes the table's speedups": "our speedup on 2 threads is 1.83x on fr1_xyz (efficiency 91.3%), the paper's 3.71x on 8 cores (46.37%)" in text,
        "without test-split runs the registry's verdict is untestable, never failed":
            "**Verdict (registered claims, test split): not testable here**" in text,
        "every registered claim is listed": "`fpfh_more_accurate`" in text and "`parallel_faster`" in text,
        "absolute times are compared by their computed factor": "are 144x shorter than the paper's" in text,
        "the step's wall time is shown": "| 12.5 | yes |" in text,
        "a missing table is reported": "*Not available: `" + os.path.join(root, "paper002_table1", "room_width.md") in text,
        "REPRODUCTION.html holds the table": page is None or "<td>40</td><td>7.00</td><td>3.50</td>" in page,
    }
    failed = [k for k, ok in checks.items() if not ok]
    if failed:
        print(text)
        sys.exit("FAIL: " + "; ".join(failed))
print("PASS")
