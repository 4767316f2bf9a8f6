#!/usr/bin/env python3
"""The layering rule (README, "Architecture"): a layer includes and links only layers below it.

  check_layers.py SOURCE_DIR LAYERS_DIR   checks every #include "..." of the tree and each target's direct
                                          links (LAYERS_DIR/<target>.txt, written by CMake at generate time)
  check_layers.py --self-test             plants an upward include, a sideways one and an upward link
                                          in a scratch tree and checks that each is reported

Prints "layering: PASS" or one line per violation and exits 1.
"""
import os
import re
import sys
import tempfile

# Folders, bottom to top, and what each may include. A folder may include itself and anything listed as
# below it. Inside rgbd_harness: core; then io and method, peers that do not include each other (the
# dataset readers fill core's SequenceInfo, the methods receive it); then synth and metrics, peers above
# io. No sideways edge: two folders of one rank never include each other.
HARNESS = ["harness/core", "harness/io", "harness/method", "harness/synth", "harness/metrics"]
ABOVE_HARNESS = ["harness/runner", "harness/analysis", "harness/cli", "algorithms/"]
INCLUDE_RULES = [
    # (folder prefix, forbidden include prefixes)
    ("harness/core/", ["harness/io", "harness/synth", "harness/metrics", "harness/method"] + ABOVE_HARNESS),
    ("harness/io/", ["harness/method", "harness/synth", "harness/metrics"] + ABOVE_HARNESS),
    ("harness/method/", ["harness/io", "harness/synth", "harness/metrics"] + ABOVE_HARNESS),
    ("harness/synth/", ["harness/metrics", "harness/method"] + ABOVE_HARNESS),
    ("harness/metrics/", ["harness/synth", "harness/method"] + ABOVE_HARNESS),
    ("algorithms/", ["harness/runner", "harness/analysis", "harness/cli"]),
    ("harness/runner/", ["harness/analysis", "harness/cli", "algorithms/"]),
    ("harness/analysis/", ["harness/cli"]),
]

# Targets, bottom to top: a target may link only targets of a lower rank (or external libraries).
RANK = {"rgbd_method": -1, "rgbd_harness": 0, "rgbd_blocks": 1, "rgbd_meshing": 1, "rgbd_baselines": 2, "rgbd_methods": 3,
        "rgbd_runner": 3, "rgbd_analysis": 4, "rgbd-bench": 5}
# Libraries no target below the analysis layer may link (the runner and harness stay light).
HEAVY = ("pcl_", "Open3D", "CGAL", "vtk")
LIGHT_TARGETS = ("rgbd_method", "rgbd_harness", "rgbd_runner")

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def include_violations(root):
    out = []
    for top in ("harness", "algorithms"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in files:
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        inc = m.group(1)
                        for prefix, forbidden in INCLUDE_RULES:
                            if rel.startswith(prefix) and any(inc.startswith(b) for b in forbidden):
                                out.append(f"{rel}:{lineno}: includes {inc}, which is not below {prefix.rstrip('/')}")
    return out


def link_violations(layers_dir):
    out = []
    if not os.path.isdir(layers_dir):
        return [f"{layers_dir}: no link records (configure the project with CMake first)"]
    found = 0
    for target, rank in RANK.items():
        path = os.path.join(layers_dir, target + ".txt")
        if not os.path.exists(path):
            out.append(f"{target}: no link record in {layers_dir}")
            continue
        found += 1
        with open(path) as f:
            links = [x for x in f.read().strip().split(";") if x]
        for lib in links:
            if lib in RANK and RANK[lib] >= rank:
                out.append(f"{target} links {lib}, which is not below it")
            if target in LIGHT_TARGETS and any(h in lib for h in HEAVY):
                out.append(f"{target} links {lib}: the harness layers must not need PCL, Open3D or CGAL")
    return out


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "algorithms/foo"))
        os.makedirs(os.path.join(tmp, "harness/runner"))
        os.makedirs(os.path.join(tmp, "layers"))
        with open(os.path.join(tmp, "algorithms/foo/foo.cpp"), "w") as f:
            f.write('#include "harness/method/method.hpp"\n#include "harness/runner/csv.hpp"\n')
        with open(os.path.join(tmp, "harness/runner/ok.cpp"), "w") as f:
            f.write('#include "harness/io/csv.hpp"\n')
        os.makedirs(os.path.join(tmp, "harness/io"))
        with open(os.path.join(tmp, "harness/io/sideways.cpp"), "w") as f:  # a peer of method: sideways
            f.write('#include "harness/core/pose.hpp"\n#include "harness/method/method.hpp"\n')
        for target in RANK:
            with open(os.path.join(tmp, "layers", target + ".txt"), "w") as f:
                f.write({"rgbd_methods": "rgbd_blocks;rgbd_runner", "rgbd_runner": "rgbd_harness;Open3D::Open3D"}
                        .get(target, "rgbd_harness" if target not in ("rgbd_harness", "rgbd_method") else "Eigen3::Eigen") + "\n")
        inc = include_violations(tmp)
        links = link_violations(os.path.join(tmp, "layers"))
        expected = [
            any("algorithms/foo/foo.cpp:2: includes harness/runner/csv.hpp" in v for v in inc),
            any("harness/io/sideways.cpp:2: includes harness/method/method.hpp" in v for v in inc),
            len(inc) == 2,
            any("rgbd_methods links rgbd_runner" in v for v in links),
            any("rgbd_runner links Open3D::Open3D" in v for v in links),
        ]
        for v in inc + links:
            print("  caught:", v)
        if all(expected):
            print("self-test: PASS")
            return 0
        print("self-test: FAIL", expected)
        return 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 3:
        print(__doc__)
        return 2
    problems = include_violations(argv[1]) + link_violations(argv[2])
    for p in problems:
        print(p)
    if problems:
        print(f"layering: FAIL ({len(problems)} violation(s))")
        return 1
    print("layering: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
