#!/usr/bin/env bash
# Installs the Debian 12 (bookworm) packages rgbd-bench needs. Idempotent: packages already present are
# skipped, so a second run costs a second.
#   bash scripts/setup.sh        everything: build, tests, plots, sanitizers, Slurm (scripts/test.sh, CI)
#   bash scripts/setup.sh main   what the main job needs: build rgbd-bench and draw its plots
# A failure says in one line what to do (no network or a broken package source, no sudo, a full disk).
set -euo pipefail
MAIN=(
  build-essential cmake ninja-build git pkg-config ca-certificates   # ninja: scripts/cmake_generator.sh
  ccache   # scripts/compiler_cache.sh: a rebuild, or a second clone, reuses the objects compiled before
  libeigen3-dev libopencv-dev libopencv-contrib-dev libpcl-dev libcgal-dev libopen3d-dev libceres-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libembree-dev libassimp-dev zlib1g-dev
  libmeshoptimizer-dev libmd4c-dev libmd4c-html0-dev   # report.html: display meshes, Markdown to HTML
  libxxhash-dev   # the frame cache's content hash (harness/io/frame_cache.hpp)
  libgtest-dev libgmock-dev libbenchmark-dev   # found at configure time, so one build folder serves both scripts
  python3 python3-numpy python3-matplotlib python3-yaml   # python3-yaml: the claims registry (scripts/verdicts.py)
  python3-open3d   # examples/python_open3d: a method outside the tree, through the subprocess protocol
)
TESTS=(
  xvfb xauth   # a headless X display for the mesh previews (Open3D's visualiser): xvfb-run
  clang libclang-rt-14-dev libomp-14-dev   # libFuzzer and the sanitizers of scripts/fuzz.sh (libomp: clang's OpenMP)
  slurm-wlm munge   # the single-node Slurm cluster of tests/slurm_array.sh
  chromium   # report.html in a real browser (CTest web.review_page_in_chromium; Node and npm are the machine's own)
  clang-format-14   # the style check of scripts/format_check.sh (CTest format.clang_format)
  libspng-dev   # bench_frame_decode's second decoder, beside OpenCV's and the frame cache
)
case "${1:-all}" in
  main) PACKAGES=("${MAIN[@]}") ;;
  all) PACKAGES=("${MAIN[@]}" "${TESTS[@]}") ;;
  *) echo "usage: bash scripts/setup.sh [main|all]" >&2; exit 2 ;;
esac
fail() { echo "setup: $*" >&2; exit 1; }
command -v dpkg-query >/dev/null || fail "no dpkg: this script installs Debian 12 packages; install the ones listed in scripts/setup.sh by hand"
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || fail "${#missing[@]} packages missing and no sudo: run as root, or install: ${missing[*]}"
  SUDO="sudo"
fi
# apt needs about 2 GiB for these libraries and their dependencies (PCL, Open3D and OpenCV pull many).
free_kib=$(df -Pk /var/cache/apt 2>/dev/null | awk 'NR==2 {print $4}')
[ -z "$free_kib" ] || [ "$free_kib" -ge 2097152 ] ||
  fail "only $((free_kib / 1024)) MiB free under /var/cache/apt, the packages need about 2 GiB: free some disk space"
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp)
$SUDO apt-get update -qq >"$log" 2>&1 ||
  fail "apt-get update failed (no network, or a broken package source in /etc/apt/sources.list*): $(grep -m1 -E '^(E|W):' "$log" || tail -1 "$log")"
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$log" 2>&1 ||
  fail "apt-get install failed: $(grep -m1 -E '^E:' "$log" || tail -1 "$log") (a package unknown to your sources needs Debian 12 bookworm's main repository)"
rm -f "$log"
echo "setup: installed"
