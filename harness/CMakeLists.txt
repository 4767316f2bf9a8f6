# The harness: every layer that knows no method (methods arrive through the registry). One folder is one
# target is one layer (docs/architecture.md; tests/layering/check_layers.py): a target's sources are its
# folder's .cpp files, so a file cannot sit in one layer's folder and build into another's target. None of
# these targets links PCL, Open3D or CGAL.
#
# Each folder compiles as one unity batch (cmake/unity_build.cmake): the targets build side by side, and
# within one the batch compiles the shared header-only libraries once.
function(rgbd_folder_library target folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${target} STATIC ${sources})
  rgbd_unity(${target} 16)
endfunction()

# Rank 0, core: frames, intrinsics, poses, trajectories, timing, errors. With rgbd_method, what a method built
# outside this tree links (the installed RgbdBench::method, or inside a plug-in's shared library: hence
# position-independent, like every target here).
rgbd_folder_library(rgbd_core core)
target_include_directories(rgbd_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:include/rgbd-bench>
                           ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rgbd_core PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
target_compile_features(rgbd_core PUBLIC cxx_std_17)

# Rank 1, method: the interface a method implements and its parameter tables.
rgbd_folder_library(rgbd_method method)
target_link_libraries(rgbd_method PUBLIC rgbd_core)
add_library(RgbdBench::method ALIAS rgbd_method)

# Rank 1, io: dataset readers (TUM, Redwood), images, trajectories, CSV, Markdown tables, atomic files.
rgbd_folder_library(rgbd_io io)
# xxHash (Debian libxxhash-dev): the frame cache's content hash (io/frame_cache.hpp). Linked by name, so the
# installed package's export names no machine's path.
find_path(RGBD_XXHASH_INCLUDE xxhash.h REQUIRED)
find_library(RGBD_XXHASH_LIBRARY xxhash REQUIRED)
target_link_libraries(rgbd_io PUBLIC rgbd_core PRIVATE ZLIB::ZLIB xxhash)  # zlib: gzipped per-pair and per-frame files
# Where ../shared/datasets is found unless RGBD_BENCH_DATA or --data-root says otherwise (io/data_root.cpp).
target_compile_definitions(rgbd_io PUBLIC RGBD_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Rank 1, synth/config: a synthetic sequence as data (the generator's settings, the Kinect model's options,
# the folder a description names), so that the experiment file can describe one without the renderer.
rgbd_folder_library(rgbd_synth_config synth/config)
target_link_libraries(rgbd_synth_config PUBLIC rgbd_core)

# Rank 2, registry: key -> factory, plug-ins (dl) and subprocess methods (nlohmann_json: the protocol).
rgbd_folder_library(rgbd_registry registry)
target_link_libraries(rgbd_registry PUBLIC rgbd_method nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})

# Rank 2, synth: the synthetic Kinect (Embree ray casting, Assimp mesh files).
rgbd_folder_library(rgbd_synth synth)
target_link_libraries(rgbd_synth PUBLIC rgbd_io rgbd_synth_config PRIVATE embree assimp::assimp)

# Rank 2, metrics: ATE, RPE, per-pair errors, statistics and intervals (docs/metrics.md).
rgbd_folder_library(rgbd_metrics metrics)
target_link_libraries(rgbd_metrics PUBLIC rgbd_io)

# Rank 3, results: the contract between running and reporting. The experiment file, the splits, published
# figures, the declared columns of runs/pairs/frames.csv, summary.json, meta.json, a folder's fused maps.
# Neither the renderer nor the method loader: a synthetic dataset and a method's key are data here.
rgbd_folder_library(rgbd_results results)
target_link_libraries(rgbd_results PUBLIC rgbd_method rgbd_synth_config rgbd_metrics yaml-cpp nlohmann_json::nlohmann_json)

# Rank 4, report: reads results folders only. report.md, the comparison tables, plots' data, the CI gate,
# the leaderboard, paired comparisons.
rgbd_folder_library(rgbd_report report)
target_link_libraries(rgbd_report PUBLIC rgbd_results PRIVATE meshoptimizer::meshoptimizer md4c::md4c-html)
# report.html's style sheet and scripts, the committed build of web/ (web/README.md), compiled in.
set(web_dist ${PROJECT_SOURCE_DIR}/web/dist)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
                   COMMAND ${CMAKE_COMMAND} -DDIST=${web_dist} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
                           -P ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake
                   DEPENDS ${web_dist}/page.css ${web_dist}/tables.js ${web_dist}/review.js
                           ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake)
target_sources(rgbd_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Rank 4, runner (the report's peer): the execution policy, cells, the results writer, the pairwise
# benchmark, the cluster. It writes results; the command line writes the report after it.
rgbd_folder_library(rgbd_runner runner)
target_link_libraries(rgbd_runner PUBLIC rgbd_results rgbd_registry rgbd_synth)
