# The harness layers below the methods. Neither target links PCL, Open3D or CGAL (tests/layering checks).

# Layers 1-2 and the method interface: core types, I/O, synthetic scenes (Embree ray casting, Assimp mesh files), metrics, parameters and the
# registry (which knows methods only through harness/method/method.hpp).
add_library(rgbd_harness STATIC
  core/pose.cpp
  core/backproject.cpp
  core/intrinsics.cpp
  core/memory.cpp
  io/tum_lists.cpp
  io/image_io.cpp
  io/trajectory_io.cpp
  io/atomic_file.cpp
  io/csv.cpp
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
  synth/mesh.cpp
  synth/mesh_scene.cpp
  synth/mesh_file.cpp
  synth/raycaster.cpp
  synth/kinect_model.cpp
  synth/kinect_renderer.cpp
  metrics/stats.cpp
  metrics/ate.cpp
  metrics/rpe.cpp
  metrics/pair_error.cpp
  metrics/evaluate.cpp
  metrics/uncertainty.cpp
  method/params.cpp
  method/registry.cpp
)
target_include_directories(rgbd_harness PUBLIC ${CMAKE_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rgbd_harness PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenMP::OpenMP_CXX PRIVATE embree assimp::assimp)
target_compile_definitions(rgbd_harness PUBLIC RGBD_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rgbd_unity(rgbd_harness 12)

# Layer 5: runner, execution policy, results, report, CI gate, cluster. Above the methods in the layer
# order but linked to none of them: methods arrive through the registry.
add_library(rgbd_runner STATIC
  runner/execution.cpp
  runner/summary.cpp
  runner/pairwise.cpp
  runner/published.cpp
  runner/experiment.cpp
  runner/splits.cpp
  runner/runner.cpp
  runner/run_experiment.cpp
  runner/cluster.cpp
  runner/results.cpp
  runner/results_schema.cpp
  runner/results_summary.cpp
  runner/report.cpp
  runner/mesh_report.cpp
  runner/metadata.cpp
  runner/progress.cpp
  runner/check.cpp
  runner/result_maps.cpp
  runner/plots.cpp
  runner/leaderboard.cpp
  runner/paired_compare.cpp
)
target_link_libraries(rgbd_runner PUBLIC rgbd_harness yaml-cpp nlohmann_json::nlohmann_json)
rgbd_unity(rgbd_runner 11)
