# Google Benchmark targets: speed is measured, never asserted in tests. Neither the tests nor rgbd-bench need
# them, so they are outside the default build (bench_icp_libraries alone compiles for 50 s):
# `cmake --build build --target benchmarks`, then run build/tests/benchmarks/bench_*.
add_custom_target(benchmarks)
add_executable(bench_sift_fpfh_icp EXCLUDE_FROM_ALL bench_sift_fpfh_icp.cpp)
add_dependencies(benchmarks bench_sift_fpfh_icp)
target_link_libraries(bench_sift_fpfh_icp PRIVATE rgbd_methods benchmark::benchmark)
add_executable(bench_surf EXCLUDE_FROM_ALL bench_surf.cpp)
add_dependencies(benchmarks bench_surf)
target_link_libraries(bench_surf PRIVATE rgbd_methods benchmark::benchmark)
add_executable(bench_icp_libraries EXCLUDE_FROM_ALL bench_icp_libraries.cpp)
add_dependencies(benchmarks bench_icp_libraries)
target_link_libraries(bench_icp_libraries PRIVATE rgbd_methods benchmark::benchmark Open3D::Open3D OpenMP::OpenMP_CXX)
add_executable(bench_renderer EXCLUDE_FROM_ALL bench_renderer.cpp)
add_dependencies(benchmarks bench_renderer)
target_link_libraries(bench_renderer PRIVATE rgbd_synth benchmark::benchmark Open3D::Open3D OpenMP::OpenMP_CXX)
add_executable(bench_method_boundary EXCLUDE_FROM_ALL bench_method_boundary.cpp)
add_dependencies(benchmarks bench_method_boundary)
add_dependencies(bench_method_boundary rgbd_noop_plugin rgbd-bench)
target_link_libraries(bench_method_boundary PRIVATE rgbd_registry benchmark::benchmark)
target_compile_definitions(bench_method_boundary PRIVATE RGBD_NOOP_PLUGIN="$<TARGET_FILE:rgbd_noop_plugin>"
                                                         RGBD_BENCH_EXE="$<TARGET_FILE:rgbd-bench>")
