# The harness layers below the methods. Neither target links PCL, Open3D or CGAL (tests/layering checks).

# The method interface as a library of its own (core types, parameter tables): what a method built
# outside this tree links, as the installed RgbdBench::method (cmake/RgbdBenchConfig.cmake.in) or inside a
# plug-in's shared library (hence position-independent, like every target here).
add_library(rgbd_method STATIC
  core/eigen_kernels.cpp
  core/pose.cpp
  core/intrinsics.cpp
  method/params.cpp
)
target_include_directories(rgbd_method PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:include/rgbd-bench>)
target_link_libraries(rgbd_method PUBLIC Eigen3::Eigen ${OpenCV_LIBS})
target_compile_features(rgbd_method PUBLIC cxx_std_17)
add_library(RgbdBench::method ALIAS rgbd_method)

# Layers 1-2 and the method interface: core types, I/O, synthetic scenes (Embree ray casting, Assimp mesh files), metrics, parameters and the
# registry (which knows methods only through harness/method/method.hpp).
add_library(rgbd_harness STATIC
  core/backproject.cpp
  core/memory.cpp
  io/tum_lists.cpp
  io/image_io.cpp
  io/trajectory_io.cpp
  io/atomic_file.cpp
  io/csv.cpp
  io/markdown_table.cpp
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
  method/registry.cpp
  method/plugin_method.cpp
  method/child_process.cpp
  method/exec_protocol.cpp
  method/exec_method.cpp
  method/exec_server.cpp
)
target_include_directories(rgbd_harness PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> ${OpenCV_INCLUDE_DIRS})
# dl: plug-in methods (method/plugin_method.cpp); nlohmann_json: the subprocess protocol (method/exec_protocol.hpp).
target_link_libraries(rgbd_harness PUBLIC rgbd_method Eigen3::Eigen ${OpenCV_LIBS} OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                      PRIVATE embree assimp::assimp ${CMAKE_DL_LIBS})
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
