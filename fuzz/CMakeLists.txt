# The sanitizer build (issue 11; CMake preset `sanitize`, scripts/fuzz.sh): clang with AddressSanitizer
# and UBSan over the harness layers that need no PCL, Open3D or CGAL (core, I/O, synthetic generator,
# metrics, config loader), built from their own instrumented copy of the sources. It gives the libFuzzer
# targets of the parsers, and rgbd_tests_sanitized: the unit tests of those layers (association, lists,
# intrinsics and back-projection, image I/O, ATE/RPE, experiment configs) under both
# sanitizers. Not in it: the method tests (they would need sanitized PCL / Open3D / CGAL builds) and the
# generator's (its thread-count test needs OpenMP, which Debian's clang lacks without libomp).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RGBD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
add_library(rgbd_fuzz_parsers STATIC
  ${CMAKE_SOURCE_DIR}/harness/core/pose.cpp
  ${CMAKE_SOURCE_DIR}/harness/core/intrinsics.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/tum_lists.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/trajectory_io.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/redwood_dataset.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/dataset.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/tum_dataset.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/image_io.cpp
  ${CMAKE_SOURCE_DIR}/harness/runner/experiment.cpp
  ${CMAKE_SOURCE_DIR}/harness/synth/generator.cpp
  ${CMAKE_SOURCE_DIR}/harness/synth/scene.cpp
  ${CMAKE_SOURCE_DIR}/harness/synth/texture.cpp
  ${CMAKE_SOURCE_DIR}/harness/synth/renderer.cpp
  ${CMAKE_SOURCE_DIR}/harness/synth/camera_paths.cpp
  ${CMAKE_SOURCE_DIR}/harness/core/backproject.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/atomic_file.cpp
  ${CMAKE_SOURCE_DIR}/harness/io/data_root.cpp
  ${CMAKE_SOURCE_DIR}/harness/metrics/stats.cpp
  ${CMAKE_SOURCE_DIR}/harness/metrics/ate.cpp
  ${CMAKE_SOURCE_DIR}/harness/metrics/rpe.cpp
  ${CMAKE_SOURCE_DIR}/harness/metrics/pair_error.cpp
)
target_include_directories(rgbd_fuzz_parsers PUBLIC ${CMAKE_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_compile_options(rgbd_fuzz_parsers PUBLIC ${fuzz_flags})
target_link_libraries(rgbd_fuzz_parsers PUBLIC Eigen3::Eigen ${OpenCV_LIBS} yaml-cpp)
foreach(target tum_list trajectory redwood_log experiment)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE rgbd_fuzz_parsers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

find_package(GTest REQUIRED)
add_executable(rgbd_tests_sanitized
  ${CMAKE_SOURCE_DIR}/tests/test_associate.cpp
  ${CMAKE_SOURCE_DIR}/tests/test_intrinsics.cpp
  ${CMAKE_SOURCE_DIR}/tests/test_image_io.cpp
  ${CMAKE_SOURCE_DIR}/tests/test_metrics.cpp
  ${CMAKE_SOURCE_DIR}/tests/test_experiment.cpp
)
target_include_directories(rgbd_tests_sanitized PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(rgbd_tests_sanitized PRIVATE rgbd_fuzz_parsers GTest::gtest_main)
target_link_options(rgbd_tests_sanitized PRIVATE -fsanitize=address,undefined)
set_target_properties(rgbd_tests_sanitized PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
