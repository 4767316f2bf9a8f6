# The sanitizer build (CMake preset `sanitize`, scripts/fuzz.sh): clang with AddressSanitizer and UBSan.
# The top-level CMakeLists.txt instruments every target it adds in this mode, and adds only the harness
# layers (every harness/ folder: rgbd_core up to rgbd_runner), which need no PCL, Open3D or CGAL. On them: libFuzzer targets of the
# parsers, and rgbd_tests_sanitized, the harness layers' unit tests (the same list as rgbd_tests_harness)
# under both sanitizers. Not here: the method tests (they would need sanitized PCL / Open3D / CGAL builds).
foreach(target tum_list trajectory redwood_log experiment)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE rgbd_runner)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

find_package(GTest REQUIRED)
include(${CMAKE_SOURCE_DIR}/tests/harness_tests.cmake)  # defines RGBD_HARNESS_TESTS
add_executable(rgbd_tests_sanitized ${RGBD_HARNESS_TESTS})
target_include_directories(rgbd_tests_sanitized PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(rgbd_tests_sanitized PRIVATE rgbd_runner rgbd_report GTest::gtest_main)
set_target_properties(rgbd_tests_sanitized PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
rgbd_unity(rgbd_tests_sanitized 7)
include(${CMAKE_SOURCE_DIR}/cmake/fast_link.cmake)
rgbd_fast_link(rgbd_tests_sanitized fuzz_tum_list fuzz_trajectory fuzz_redwood_log fuzz_experiment)
