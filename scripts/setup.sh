#!/usr/bin/env bash
# Installs every Debian 12 (bookworm) package rgbd-bench builds, tests and plots with.
# Idempotent: packages already present are skipped, so a second run costs a few seconds.
set -euo pipefail
PACKAGES=(
  build-essential cmake git pkg-config ca-certificates
  libeigen3-dev libopencv-dev libopencv-contrib-dev libpcl-dev libcgal-dev libopen3d-dev libceres-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib
  xvfb xauth   # a headless X display for the mesh previews (Open3D's visualiser): xvfb-run
  clang libclang-rt-14-dev libomp-14-dev   # libFuzzer and the sanitizers of scripts/fuzz.sh (libomp: clang's OpenMP)
  slurm-wlm munge   # the single-node Slurm cluster of tests/slurm_array.sh (issue 13)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
