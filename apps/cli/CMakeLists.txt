# Rank 9: the rgbd-bench executable, one file per subcommand (commands/), main.cpp dispatches.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(rgbd-bench main.cpp ${command_sources})
target_link_libraries(rgbd-bench PRIVATE rgbd_analysis rgbd_methods rgbd_runner rgbd_report CLI11::CLI11)
set_target_properties(rgbd-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
rgbd_unity(rgbd-bench 9)
include(${CMAKE_SOURCE_DIR}/cmake/fast_link.cmake)
rgbd_fast_link(rgbd-bench)
