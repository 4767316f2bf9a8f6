# libFuzzer targets for the parsers users' files go through (issue 11). Configured only with
# -DRGBD_FUZZ=ON and clang (scripts/fuzz.sh does both in build-fuzz/); each target is built with
# AddressSanitizer and UBSan, from its own instrumented copy of the sources it needs.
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
