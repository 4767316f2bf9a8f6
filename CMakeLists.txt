cmake_minimum_required(VERSION 3.22)
# C is needed by PCL's and VTK's CMake (MPI/VTK probes), see the issue's pitfalls.
project(rgbd_bench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Position-independent code everywhere: a plug-in method (harness/method/plugin/) is a shared library
# that may link the static method and block libraries. Code generation only; results do not change.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Release is -O2 everywhere (timings are only ever taken in Release).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/unity_build.cmake)

# The fuzz build (scripts/fuzz.sh, clang) needs only the parsers' dependencies: configure just those.
option(RGBD_FUZZ "build only the libFuzzer targets of fuzz/ (clang)" OFF)
# The harness and runner targets are the same ones as in the full build, compiled instrumented.
if(RGBD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RGBD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
  find_package(OpenMP REQUIRED)  # clang's: libomp
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(embree 3 REQUIRED)
  find_package(assimp REQUIRED)
  find_package(ZLIB REQUIRED)  # rgbd_io reads gzipped tables
  find_package(meshoptimizer REQUIRED)
  find_package(md4c REQUIRED)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(harness)
  add_subdirectory(fuzz)
  return()
endif()

# CTest first: CGAL's CMake files declare option(BUILD_TESTING ... OFF), which on a fresh configure would
# otherwise switch every test off (a clean clone then ran "No tests were found" and passed).
include(CTest)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)   # the synthetic Kinect's ray caster (harness/synth/raycaster.cpp)
find_package(assimp REQUIRED)     # `--scene mesh:FILE` (harness/synth/mesh_file.cpp)
find_package(meshoptimizer REQUIRED)  # the review page's display meshes (harness/report/display_mesh.cpp)
find_package(md4c REQUIRED)       # Markdown to HTML for the review page (harness/report/html_page.cpp)
find_package(Open3D REQUIRED)  # its version file accepts only an exact match; 0.16 checked below
if(Open3D_VERSION VERSION_LESS 0.16 OR Open3D_VERSION VERSION_GREATER_EQUAL 0.17)
  message(FATAL_ERROR "Open3D 0.16 expected (Debian libopen3d-dev), found ${Open3D_VERSION}")
endif()
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration filters features keypoints surface sample_consensus segmentation)
find_package(ZLIB REQUIRED)       # committed per-pair files are gzipped (harness/io/csv.cpp)
find_package(CGAL 5.5 REQUIRED)   # header-only; surface meshing (algorithms/blocks/meshing)
include(CGAL_Eigen3_support)      # CGAL::Eigen3_support: the sparse solver of Poisson reconstruction

# Layers as targets, one folder each, each linking only downward (docs/architecture.md;
# tests/layering/check_layers.py): harness/ holds the layers that know no method, algorithms/ the blocks,
# baselines and methods, apps/ the analyses and the command line that use both.
add_subdirectory(harness)
add_subdirectory(algorithms)
add_subdirectory(apps/analysis)
add_subdirectory(apps/cli)

# Each target's direct links and its sources, for the layering test (resolved at generate time).
set(RGBD_LAYER_TARGETS rgbd_core rgbd_method rgbd_io rgbd_synth_config rgbd_registry rgbd_synth rgbd_metrics rgbd_results rgbd_report
    rgbd_runner rgbd_blocks rgbd_meshing rgbd_baselines rgbd_methods rgbd_analysis rgbd-bench)
foreach(layer ${RGBD_LAYER_TARGETS})
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layers/${layer}.txt CONTENT "$<TARGET_PROPERTY:${layer},LINK_LIBRARIES>\n")
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layers/${layer}.sources.txt
       CONTENT "$<TARGET_PROPERTY:${layer},SOURCE_DIR>\n$<TARGET_PROPERTY:${layer},SOURCES>\n")
endforeach()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(tests/benchmarks)
endif()

# The installed package (docs/external-methods.md): `cmake --install build --prefix P` gives P/bin/rgbd-bench,
# the method interface's and the blocks' headers and libraries, and a CMake package config, so a method in
# its own repository writes find_package(RgbdBench REQUIRED) and links RgbdBench::method (or, with
# COMPONENTS blocks, RgbdBench::blocks). examples/plugin_icp is such a project; tests build it from a
# temporary prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(RGBD_INCLUDE_DEST ${CMAKE_INSTALL_INCLUDEDIR}/rgbd-bench)
set(RGBD_CMAKE_DEST ${CMAKE_INSTALL_LIBDIR}/cmake/RgbdBench)
file(STRINGS harness/method/plugin/rgbd_bench_plugin.h abi_line REGEX "define RGBD_BENCH_PLUGIN_ABI_VERSION")
string(REGEX MATCH "[0-9]+" RGBD_PLUGIN_ABI "${abi_line}")
install(TARGETS rgbd-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(target core method io metrics blocks)
  set_target_properties(rgbd_${target} PROPERTIES EXPORT_NAME ${target})
endforeach()
install(TARGETS rgbd_core rgbd_method EXPORT RgbdBenchMethod ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS rgbd_io rgbd_metrics rgbd_blocks EXPORT RgbdBenchBlocks ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY harness/core harness/io harness/metrics harness/method
        DESTINATION ${RGBD_INCLUDE_DEST}/harness FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(DIRECTORY algorithms/blocks DESTINATION ${RGBD_INCLUDE_DEST}/algorithms FILES_MATCHING PATTERN "*.hpp")
install(EXPORT RgbdBenchMethod NAMESPACE RgbdBench:: FILE RgbdBenchMethodTargets.cmake DESTINATION ${RGBD_CMAKE_DEST})
install(EXPORT RgbdBenchBlocks NAMESPACE RgbdBench:: FILE RgbdBenchBlocksTargets.cmake DESTINATION ${RGBD_CMAKE_DEST})
configure_package_config_file(cmake/RgbdBenchConfig.cmake.in ${CMAKE_BINARY_DIR}/RgbdBenchConfig.cmake
                              INSTALL_DESTINATION ${RGBD_CMAKE_DEST} PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a new minor release may change the method interface, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/RgbdBenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/RgbdBenchConfig.cmake ${CMAKE_BINARY_DIR}/RgbdBenchConfigVersion.cmake
        DESTINATION ${RGBD_CMAKE_DEST})
