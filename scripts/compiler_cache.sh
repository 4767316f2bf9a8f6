# Sourced by scripts/build.sh and scripts/fuzz.sh: compile through ccache where it is installed (scripts/setup.sh
# installs Debian's), so that a rebuild, or a fresh clone on a machine that built the tree before, reuses the
# objects of the same sources and flags instead of compiling them again. Paths are hashed relative to the
# checkout (base_dir, no hash of the working directory), so clones in different folders share entries. A launcher
# or ccache setting already in the environment wins; RGBD_BENCH_NO_CCACHE=1 compiles without it.
if [ -z "${RGBD_BENCH_NO_CCACHE:-}" ] && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
