#!/usr/bin/env python3
"""Every committed reference run was made at a clean revision: each git-tracked results/*/meta.json and
results/tuning/*/meta.json says dirty = false and names a revision of this repository. The tuning records
are history (their README says so) and no report reads them. Prints PASS."""
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
tracked = subprocess.run(["git", "-C", REPO, "ls-files", "results/*meta.json"], capture_output=True, text=True,
                         check=True).stdout.split()
failed = []
if not tracked:
    failed.append("no committed meta.json found (not a git checkout?)")
for path in tracked:
    git = json.load(open(os.path.join(REPO, path))).get("git", {})
    if git.get("dirty") is not False:
        failed.append(f"{path}: made from a dirty tree (revision {git.get('revision', '?')[:12]})")
    rev = git.get("revision", "")
    if subprocess.run(["git", "-C", REPO, "cat-file", "-e", rev + "^{commit}"], capture_output=True).returncode != 0:
        failed.append(f"{path}: revision {rev[:12] or '?'} is not a commit of this repository")
readme = os.path.join(REPO, "results", "tuning", "README.md")
if not os.path.exists(readme) or "history" not in open(readme).read():
    failed.append("results/tuning/README.md must say that the tuning records are history")
for script in ("reproduction_report.py",):
    if "results/tuning" in open(os.path.join(REPO, "scripts", script)).read():
        failed.append(f"scripts/{script} reads results/tuning, which is history")
for f in failed:
    print("FAIL:", f)
print("PASS" if not failed else f"{len(failed)} failures")
sys.exit(1 if failed else 0)
