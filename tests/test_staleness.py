#!/usr/bin/env python3
"""The report's staleness check (scripts/reproduction_report.py `currency`): a reference run is current
until a commit touches a source folder it depends on; a planted change there makes it stale since that
commit, a change elsewhere does not, and a dirty run is never current. Prints PASS."""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import reproduction_report as rr  # noqa: E402


def git(repo, *args):
    return subprocess.run(["git", "-C", repo, *args], capture_output=True, text=True, check=True).stdout.strip()


with tempfile.TemporaryDirectory() as repo:
    git(repo, "init", "-q")
    git(repo, "config", "user.email", "t@t")
    git(repo, "config", "user.name", "t")
    os.makedirs(os.path.join(repo, "algorithms", "micp"))
    os.makedirs(os.path.join(repo, "docs"))
    open(os.path.join(repo, "algorithms", "micp", "micp.cpp"), "w").write("int a;\n")
    open(os.path.join(repo, "docs", "x.md"), "w").write("x\n")
    git(repo, "add", "-A")
    git(repo, "commit", "-q", "-m", "run here")
    run_rev = git(repo, "rev-parse", "HEAD")
    sources = ["algorithms/micp"]
    checks = {}
    checks["current at its own revision"] = rr.currency(repo, run_rev, False, sources) == "current"
    open(os.path.join(repo, "docs", "x.md"), "w").write("y\n")
    git(repo, "commit", "-q", "-am", "docs only")
    checks["a change outside its sources leaves it current"] = rr.currency(repo, run_rev, False, sources) == "current"
    open(os.path.join(repo, "algorithms", "micp", "micp.cpp"), "w").write("int b;\n")
    git(repo, "commit", "-q", "-am", "planted change")
    planted = git(repo, "rev-parse", "HEAD")
    got = rr.currency(repo, run_rev, False, sources)
    checks["a planted change under its sources makes it stale since that commit"] = got == f"stale since {planted[:12]} (1 commits under its sources)"
    checks["a dirty run is not current"] = rr.currency(repo, planted, True, sources).startswith("dirty")
    checks["an unknown revision is said so"] = rr.currency(repo, "0" * 40, False, sources) == "unknown revision"
failed = [k for k, ok in checks.items() if not ok]
for k in failed:
    print("FAIL:", k, "-", got if "planted" in k else "")
print("PASS" if not failed else "FAIL")
sys.exit(1 if failed else 0)
