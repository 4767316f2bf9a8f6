#!/usr/bin/env python3
"""The layering rule (docs/architecture.md): one folder is one target is one layer, and a layer includes and
links only layers below it. Two layers of one rank are peers: neither includes the other (no sideways edge).

  check_layers.py SOURCE_DIR LAYERS_DIR   checks every #include "..." of the tree, each target's direct links
                                          (LAYERS_DIR/<target>.txt) and its sources (LAYERS_DIR/<target>
                                          .sources.txt: the target's source folder, then its sources; each
                                          must lie in the target's own folder), both written by CMake
  check_layers.py --self-test             plants an upward include, a sideways one, a method including the
                                          runner, the results layer including the renderer, an upward link, a
                                          method linking the results layer, the report linking the method
                                          loader through the layers below it and a source outside its folder
                                          in a scratch tree; each must be reported

Prints "layering: PASS" or one line per violation and exits 1.
"""
import os
import re
import sys
import tempfile

# (rank, folder, target), bottom to top: the one list docs/architecture.md's table is checked against. A file
# belongs to the longest folder that prefixes its path ("algorithms" holds the methods' own folders and
# methods.cpp, what blocks/ and baselines/ do not).
LAYERS = [
    (0, "harness/core", "rgbd_core"),
    (1, "harness/method", "rgbd_method"),
    (1, "harness/io", "rgbd_io"),
    (1, "harness/synth/config", "rgbd_synth_config"),
    (2, "harness/registry", "rgbd_registry"),
    (2, "harness/synth", "rgbd_synth"),
    (2, "harness/metrics", "rgbd_metrics"),
    (3, "harness/results", "rgbd_results"),
    (4, "harness/report", "rgbd_report"),
    (4, "harness/runner", "rgbd_runner"),
    (5, "algorithms/blocks", "rgbd_blocks"),
    (5, "algorithms/blocks/meshing", "rgbd_meshing"),
    (6, "algorithms/baselines", "rgbd_baselines"),
    (7, "algorithms", "rgbd_methods"),
    (8, "apps/analysis", "rgbd_analysis"),
    (9, "apps/cli", "rgbd-bench"),
]
RANK = {target: rank for rank, _, target in LAYERS}
# Beyond the ranks: the blocks, baselines and methods see the harness only through the method interface and
# the data layers below it (the runner knows them only through the registry, and they never know the
# runner). So algorithms/ may not include, and its targets may not link, what runs and reports experiments.
NOT_FOR_ALGORITHMS = ["harness/results", "harness/report", "harness/runner"]
ALGORITHM_TARGETS = ("rgbd_blocks", "rgbd_meshing", "rgbd_baselines", "rgbd_methods")
FOLDER = {target: folder for _, folder, target in LAYERS}
# Layers true to their names: the contract between running and reporting, and the report that reads results
# folders only, know neither the renderer of synthetic data (Embree, assimp) nor the method loader (dlopen,
# child processes), although both rank below them. Checked on includes and on every library the target
# links, directly or through the layers it links.
NOT_BELOW = {"harness/results": ["harness/synth", "harness/registry"],
             "harness/report": ["harness/synth", "harness/registry"]}
NOT_LINKED = {"rgbd_results": ("rgbd_synth", "rgbd_registry", "embree", "assimp", "dl"),
              "rgbd_report": ("rgbd_synth", "rgbd_registry", "embree", "assimp", "dl")}
# Libraries the layers that know no method may not link (the harness stays light): everything in harness/.
HEAVY = ("pcl_", "Open3D", "CGAL", "vtk")
LIGHT_TARGETS = tuple(t for _, folder, t in LAYERS if folder.startswith("harness/"))
SCANNED = ("harness", "algorithms", "apps")

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(path):
    """(rank, folder) of the layer a repository path belongs to, or None outside every layer."""
    best = None
    for rank, folder, _ in LAYERS:
        if (path == folder or path.startswith(folder + "/")) and (best is None or len(folder) > len(best[1])):
            best = (rank, folder)
    return best


def include_violations(root):
    out = []
    for top in SCANNED:
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                own = layer_of(rel)
                if own is None:
                    out.append(f"{rel}: in no layer's folder")
                    continue
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        other = layer_of(m.group(1)) if m else None
                        if other is not None and own[1].startswith("algorithms") and other[1] in NOT_FOR_ALGORITHMS:
                            out.append(f"{rel}:{lineno}: includes {m.group(1)}: a method knows the harness only "
                                       "through the method interface, never the runner, results or report")
                            continue
                        if other is not None and other[1] in NOT_BELOW.get(own[1], []):
                            out.append(f"{rel}:{lineno}: includes {m.group(1)}: {own[1]} may not know {other[1]} "
                                       "(docs/architecture.md, layers true to their names)")
                            continue
                        if other is None or other[1] == own[1] or other[0] < own[0]:
                            continue
                        how = "a peer of" if other[0] == own[0] else "above"
                        out.append(f"{rel}:{lineno}: includes {m.group(1)}, which is {how} {own[1]}")
    return out


def read_list(path):
    with open(path) as f:
        return [x for x in f.read().strip().split(";") if x]


def forbidden_library(lib, names):
    """Whether a link item is one of `names`: a target, or a library such as embree, assimp::assimp, dl."""
    base = lib.split("::")[-1]
    return any(base == n or base.startswith(n + ".") or lib == n for n in names)


def closure(target, links):
    """Every library `target` links, directly or through the layer targets it links."""
    seen, todo = [], list(links.get(target, []))
    while todo:
        lib = todo.pop()
        if lib in seen:
            continue
        seen.append(lib)
        todo += links.get(lib, [])
    return seen


def link_violations(layers_dir):
    out = []
    if not os.path.isdir(layers_dir):
        return [f"{layers_dir}: no link records (configure the project with CMake first)"]
    links = {t: read_list(os.path.join(layers_dir, t + ".txt")) for t in RANK
             if os.path.exists(os.path.join(layers_dir, t + ".txt"))}
    for target, names in NOT_LINKED.items():
        for lib in closure(target, links):
            if forbidden_library(lib, names):
                out.append(f"{target} links {lib} (directly or through a layer): {FOLDER[target]} may not need it")
    for target, rank in RANK.items():
        path = os.path.join(layers_dir, target + ".txt")
        if not os.path.exists(path):
            out.append(f"{target}: no link record in {layers_dir}")
            continue
        for lib in read_list(path):
            if lib in RANK and RANK[lib] >= rank:
                out.append(f"{target} links {lib}, which is not below it")
            elif target in ALGORITHM_TARGETS and lib in RANK and FOLDER[lib] in NOT_FOR_ALGORITHMS:
                out.append(f"{target} links {lib}: a method knows the harness only through the method interface")
            if target in LIGHT_TARGETS and any(h in lib for h in HEAVY):
                out.append(f"{target} links {lib}: the harness layers must not need PCL, Open3D or CGAL")
    return out


def source_violations(root, layers_dir):
    """Each target builds only files of its own folder: the folder list and the target list are one list."""
    out = []
    root = os.path.realpath(root)
    build = os.path.realpath(os.path.dirname(os.path.abspath(layers_dir)))  # generated files (unity batches)
    for target in RANK:
        path = os.path.join(layers_dir, target + ".sources.txt")
        if not os.path.exists(path):
            out.append(f"{target}: no source record in {layers_dir}")
            continue
        with open(path) as f:
            source_dir, _, sources = f.read().partition("\n")
        for src in [x for x in sources.strip().split(";") if x]:
            full = os.path.realpath(os.path.join(source_dir, src))
            rel = os.path.relpath(full, root).replace(os.sep, "/")
            if full.startswith(build + os.sep) or rel.startswith(".."):
                continue
            own = layer_of(rel)
            if own is None or own[1] != FOLDER[target]:
                out.append(f"{target} builds {rel}, which is not in its folder {FOLDER[target]}")
    return out


def plant(tmp, rel, text):
    os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
    with open(os.path.join(tmp, rel), "w") as f:
        f.write(text)


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        plant(tmp, "algorithms/foo/foo.cpp", '#include "harness/method/method.hpp"\n#include "apps/cli/command.hpp"\n')
        plant(tmp, "harness/report/ok.cpp", '#include "harness/results/experiment.hpp"\n#include "harness/io/csv.hpp"\n')
        plant(tmp, "harness/io/sideways.cpp", '#include "harness/core/pose.hpp"\n#include "harness/method/method.hpp"\n')
        plant(tmp, "algorithms/blocks/x.cpp", '#include "algorithms/blocks/meshing/poisson.hpp"\n')
        plant(tmp, "algorithms/bar/bar.cpp", '#include "harness/runner/runner.hpp"\n')  # below by rank, still out
        plant(tmp, "harness/results/synthetic.cpp", '#include "harness/synth/config/sequence_config.hpp"\n'
                                                   '#include "harness/synth/generator.hpp"\n')  # the data, not the renderer
        for target in RANK:
            links = {"rgbd_runner": "rgbd_report;rgbd_methods;Open3D::Open3D", "rgbd_baselines": "rgbd_blocks;rgbd_results",
                     "rgbd_report": "rgbd_results", "rgbd_results": "rgbd_metrics;rgbd_synth_config",
                     "rgbd_metrics": "rgbd_io;rgbd_registry", "rgbd_registry": "rgbd_method;dl"}
            plant(tmp, f"build/layers/{target}.txt", links.get(target, "Eigen3::Eigen") + "\n")
            sources = {"rgbd_report": "report.cpp;../runner/runner.cpp"}
            plant(tmp, f"build/layers/{target}.sources.txt", os.path.join(tmp, FOLDER[target]) + "\n" + sources.get(target, "") + "\n")
        inc = include_violations(tmp)
        links = link_violations(os.path.join(tmp, "build", "layers"))
        sources = source_violations(tmp, os.path.join(tmp, "build", "layers"))
        expected = [
            any("algorithms/foo/foo.cpp:2: includes apps/cli/command.hpp, which is above" in v for v in inc),
            any("harness/io/sideways.cpp:2: includes harness/method/method.hpp, which is a peer of" in v for v in inc),
            any("algorithms/blocks/x.cpp:1: includes algorithms/blocks/meshing/poisson.hpp, which is a peer" in v
                for v in inc),
            any("algorithms/bar/bar.cpp:1: includes harness/runner/runner.hpp: a method knows" in v for v in inc),
            any("harness/results/synthetic.cpp:2: includes harness/synth/generator.hpp: harness/results may not know "
                "harness/synth" in v for v in inc),
            len(inc) == 5,
            any("rgbd_report links rgbd_registry (directly or through a layer)" in v for v in links),
            any("rgbd_report links dl (directly or through a layer)" in v for v in links),
            any("rgbd_results links rgbd_registry (directly or through a layer)" in v for v in links),
            any("rgbd_baselines links rgbd_results: a method knows" in v for v in links),
            any("rgbd_runner links rgbd_methods, which is not below it" in v for v in links),
            any("rgbd_runner links Open3D::Open3D" in v for v in links),
            sources == ["rgbd_report builds harness/runner/runner.cpp, which is not in its folder harness/report"],
        ]
        for v in inc + links + sources:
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
    problems = include_violations(argv[1]) + link_violations(argv[2]) + source_violations(argv[1], argv[2])
    for p in problems:
        print(p)
    if problems:
        print(f"layering: FAIL ({len(problems)} violation(s))")
        return 1
    print("layering: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
