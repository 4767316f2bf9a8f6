# The unit tests of the harness layers (every harness/ folder, rgbd_core up to rgbd_runner): no PCL, Open3D or CGAL. Shared by
# rgbd_tests_harness (tests/CMakeLists.txt) and the sanitizer build's rgbd_tests_sanitized (fuzz/).
set(RGBD_HARNESS_TESTS
  ${CMAKE_CURRENT_LIST_DIR}/test_associate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_intrinsics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_image_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_frame_cache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_bad_input_scale.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_experiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_readers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_generator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_params.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_fair_inputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_execution.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_uncertainty.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_reconstruction_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_kinect_synth.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_kinect_effects.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_results_schema.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_markdown_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_external_boundary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_review_page.cpp
)
