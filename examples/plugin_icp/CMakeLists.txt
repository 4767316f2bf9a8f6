# A registration method in its own repository, benchmarked by an installed rgbd-bench as a plug-in:
#   cmake --install <rgbd-bench build> --prefix P
#   cmake -S examples/plugin_icp -B build-icp -DCMAKE_PREFIX_PATH=P && cmake --build build-icp
#   P/bin/rgbd-bench run --method plugin:build-icp/libplugin_icp.so --dataset ...
cmake_minimum_required(VERSION 3.22)
project(plugin_icp LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(RgbdBench 0.1 REQUIRED COMPONENTS blocks)
add_library(plugin_icp MODULE plugin_icp.cpp)
set_target_properties(plugin_icp PROPERTIES PREFIX "lib")
target_link_libraries(plugin_icp PRIVATE RgbdBench::method RgbdBench::blocks)
