#!/usr/bin/env python3
"""scripts/reproduce.py reuses a step's results folder only while it is what the code gives: made at a
clean revision with no commit since under the step's sources, from the same experiment file and command
line, finished. Each condition broken in turn in a scratch repository makes the step run again; a
commit outside its sources does not. And --jobs shares the machine only between steps whose every cell
runs on one thread: the committed experiments' one-thread steps are exactly the two paper 002 steps, a
pairwise step never shares, and a profile's own `threads` decides for that profile. Prints PASS."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import reproduce  # noqa: E402


def git(repo, *args):
    return subprocess.run(["git", "-C", repo, *args], capture_output=True, text=True, check=True).stdout.strip()


def write(repo, rel, text):
    os.makedirs(os.path.dirname(os.path.join(repo, rel)), exist_ok=True)
    with open(os.path.join(repo, rel), "w") as f:
        f.write(text)


STEP = ("paper004_sequences", "run", [], None)
checks = {}
with tempfile.TemporaryDirectory() as repo:
    git(repo, "init", "-q")
    git(repo, "config", "user.email", "t@t")
    git(repo, "config", "user.name", "t")
    write(repo, "experiments/paper004_sequences.yaml", "name: paper004_sequences\n")
    write(repo, "algorithms/harris_surf_constrained/h.cpp", "int a;\n")
    write(repo, "algorithms/micp/micp.cpp", "int m;\n")
    write(repo, "harness/core/c.cpp", "int c;\n")
    write(repo, "docs/x.md", "x\n")
    write(repo, ".gitignore", "results/\n")
    git(repo, "add", "-A")
    git(repo, "commit", "-q", "-m", "run here")
    rev = git(repo, "rev-parse", "HEAD")
    out, first = reproduce.first_command(STEP, "results", "build/rgbd-bench", False)
    meta = {"git": {"revision": rev, "dirty": False}, "command_line": " ".join(first)}
    write(repo, out + "/meta.json", json.dumps(meta))
    write(repo, out + "/config.yaml", "name: paper004_sequences\n")
    times = {"paper004_sequences": {"ok": "1"}}

    def reused(t=None):
        return reproduce.reusable(STEP, "results", "build/rgbd-bench", False, times if t is None else t, repo) is not None

    checks["reused at its own revision"] = reused()
    write(repo, "docs/x.md", "y\n")
    write(repo, "algorithms/micp/micp.cpp", "int n;\n")
    git(repo, "commit", "-q", "-am", "another method and the docs")
    checks["reused after a commit outside its sources"] = reused()
    checks["runs when it did not finish"] = not reused({"paper004_sequences": {"ok": "0"}})
    write(repo, "experiments/paper004_sequences.yaml", "name: paper004_sequences\nseed: 2\n")
    checks["runs when the experiment file changed"] = not reused()
    write(repo, "experiments/paper004_sequences.yaml", "name: paper004_sequences\n")
    write(repo, "harness/core/c.cpp", "int d;\n")
    checks["runs with an uncommitted change under its sources"] = not reused()
    git(repo, "commit", "-q", "-am", "a harness change")
    checks["runs after a commit under its sources"] = not reused()
    meta["git"]["revision"] = git(repo, "rev-parse", "HEAD")
    write(repo, out + "/meta.json", json.dumps(meta))
    checks["reused again once remade at the new revision"] = reused()
    meta["command_line"] += " --profile quick"
    write(repo, out + "/meta.json", json.dumps(meta))
    checks["runs when made with another command line"] = not reused()
    meta["command_line"] = " ".join(first)
    meta["git"]["dirty"] = True
    write(repo, out + "/meta.json", json.dumps(meta))
    checks["runs when made from a dirty tree"] = not reused()
# The thread counts come from the harness's own reading of the experiment (`rgbd-bench plan --json`).
BENCH = os.path.abspath(os.environ.get("RGBD_BENCH") or os.path.join(reproduce.REPO, "build", "rgbd-bench"))
if not os.access(BENCH, os.X_OK):
    print(f"FAIL: {BENCH} is not built (the one-thread checks ask its plan)")
    sys.exit(1)
by_name = {s[0]: s for s in reproduce.STEPS}
checks["--jobs shares only the one-thread steps"] = (
    [s[0] for s in reproduce.STEPS if reproduce.one_thread(s, False, BENCH)] == ["paper002_table1", "claims_paper002"])
checks["a pairwise step never shares"] = not reproduce.one_thread(by_name["paper004_outliers"], False, BENCH)
with tempfile.TemporaryDirectory() as scratch:
    saved = reproduce.REPO
    reproduce.REPO = scratch
    body = "datasets: [{path: /nowhere}]\nmethods: [{method: m}]\n"
    write(scratch, "experiments/x.yaml", "name: x\nthreads: 1\nprofiles: {quick: {threads: [1, 2]}, solo: {max_frames: 3}}\n" + body)
    checks["a profile's threads decide for it"] = (reproduce.one_thread(("x", "run", [], None), False, BENCH) and
                                                   not reproduce.one_thread(("x", "run", [], None), True, BENCH) and
                                                   reproduce.one_thread(("x", "run", [], "solo"), False, BENCH))
    write(scratch, "experiments/x.yaml", "name: x\nprofiles: {quick: {max_frames: 3}}\n" + body)
    checks["no threads key is the harness's default, one"] = reproduce.one_thread(("x", "run", [], None), True, BENCH)
    reproduce.REPO = saved
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k)
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
