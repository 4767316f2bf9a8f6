# Sourced by the build scripts. `cmake_generator DIR` prints the generator arguments for configuring DIR:
# "-G Ninja" when ninja is installed and DIR has not been configured yet, nothing otherwise (a configured
# folder keeps its generator, since CMake refuses to switch one; without ninja CMake's default applies).
# Why Ninja: CMake's Makefiles build a target's objects only after every target it links is built, so the
# harness layers, the blocks and the test binaries compile one target after another; Ninja waits only
# for what a step needs. Measured with scripts/build_profile.sh --compare (README, "Architecture").
cmake_generator() {
  if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
    echo "-G Ninja"
  fi
}
