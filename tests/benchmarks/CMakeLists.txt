# Google Benchmark targets (built, not run by ctest: speed is measured, never asserted in tests).
add_executable(bench_sift_fpfh_icp bench_sift_fpfh_icp.cpp)
target_link_libraries(bench_sift_fpfh_icp PRIVATE rgbd_methods benchmark::benchmark)
add_executable(bench_surf bench_surf.cpp)
target_link_libraries(bench_surf PRIVATE rgbd_methods benchmark::benchmark)
add_executable(bench_icp_libraries bench_icp_libraries.cpp)
target_link_libraries(bench_icp_libraries PRIVATE rgbd_methods benchmark::benchmark Open3D::Open3D OpenMP::OpenMP_CXX)
add_executable(bench_renderer bench_renderer.cpp)
target_link_libraries(bench_renderer PRIVATE rgbd_harness benchmark::benchmark Open3D::Open3D OpenMP::OpenMP_CXX)
