# Unity builds for the targets whose files are cheap on their own but each re-read and re-compile the same
# header-only libraries (CLI11, nlohmann/json, yaml-cpp, GoogleTest, Eigen): their batches compile those
# inline functions once instead of once per file. Measured on a 2-vCPU EPYC: rgbd-bench's 18 files 142 s of
# wall time at -j2, as two batches 34 s (scripts/build_profile.sh profiles a whole clean build). The building
# blocks, meshing and methods stay one algorithm per file: their time is template instantiation, which a
# batch does not share, and per-file objects keep their rebuilds small. Precompiled headers were tried and
# measured first: GCC's PCH saved 2-3 s of a 12-18 s file and cost 15-40 s per target to build (a 200-350 MB
# .gch), since the time goes into compiling the inline functions, not parsing them. RGBD_UNITY_BUILD=OFF
# builds every file on its own (the build a name clash between two files of a batch is debugged with).
option(RGBD_UNITY_BUILD "compile the light targets in batches (CMake UNITY_BUILD)" ON)

# rgbd_unity(TARGET BATCH): at most BATCH files per unity file. A large target takes a BATCH that gives at
# least two batches to spread over the cores; each harness/ folder is a small target of its own and one
# batch (harness/CMakeLists.txt), since the folders build side by side.
function(rgbd_unity target batch)
  if(RGBD_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
    # GCC takes a source file included into a unity file for a header, and warns on every class with a base
    # in that file's anonymous namespace (gtest fixtures): the warning is about headers, not this code.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
endfunction()
