# Layers 1-2: core types, I/O, synthetic scenes, metrics, the method interface.
add_library(rgbd_harness STATIC
  core/pose.cpp
  core/backproject.cpp
  core/intrinsics.cpp
  core/memory.cpp
  io/tum_lists.cpp
  io/image_io.cpp
  io/trajectory_io.cpp
  io/atomic_file.cpp
  io/ply_writer.cpp
  io/tum_dataset.cpp
  io/redwood_dataset.cpp
  io/dataset.cpp
  io/data_root.cpp
  synth/texture.cpp
  synth/scene.cpp
  synth/renderer.cpp
  synth/camera_paths.cpp
  synth/generator.cpp
  metrics/stats.cpp
  metrics/ate.cpp
  metrics/rpe.cpp
  metrics/pair_error.cpp
  metrics/evaluate.cpp
  method/params.cpp
)
target_include_directories(rgbd_harness PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rgbd_harness PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
target_include_directories(rgbd_harness PUBLIC ${OpenCV_INCLUDE_DIRS})

# Layer 5: registry, runner, results, report. Knows methods only through harness/method/method.hpp.
add_library(rgbd_runner STATIC
  runner/registry.cpp
  runner/summary.cpp
  runner/pairwise.cpp
  runner/published.cpp
  runner/experiment.cpp
  runner/runner.cpp
  runner/run_experiment.cpp
  runner/cluster.cpp
  runner/csv.cpp
  runner/results.cpp
  runner/report.cpp
  runner/metadata.cpp
  runner/progress.cpp
  runner/check.cpp
  runner/mesh_results.cpp
  runner/result_maps.cpp
  runner/room_width.cpp
  runner/cloud_error.cpp
  runner/time_offset.cpp
  runner/plots.cpp
)
target_compile_definitions(rgbd_runner PRIVATE RGBD_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rgbd_runner PUBLIC rgbd_harness rgbd_blocks rgbd_meshing yaml-cpp nlohmann_json::nlohmann_json)
