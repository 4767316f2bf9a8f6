# Precompiled headers: the heavy third-party headers parsed once per target instead of once per file.
# Measured per include on a 2-vCPU EPYC at -O2: CLI11 8.8 s, CGAL's kernel 11.7 s, pcl/registration/icp.h 8.2 s,
# pcl/kdtree 5.5 s, pcl/point_types 4.9 s, nlohmann/json 2.8 s, Eigen/Dense 2.3 s, gtest 2.0 s, OpenCV core 1.7 s;
# the 18 files of rgbd-bench spent 272 s of a 1230 s clean build mostly re-reading CLI11 (scripts/build_profile.sh).
# Only system headers go in, never the project's own: a project header change then rebuilds what includes
# it, not the whole target. RGBD_PRECOMPILED_HEADERS=OFF compiles every file on its own (the same objects).
option(RGBD_PRECOMPILED_HEADERS "precompile the heavy third-party headers per target" ON)

set(RGBD_PCH_BASE <algorithm> <functional> <map> <memory> <sstream> <string> <vector>
                  <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp>)
set(RGBD_PCH_RESULTS ${RGBD_PCH_BASE} <yaml-cpp/yaml.h> <nlohmann/json.hpp>)
set(RGBD_PCH_PCL ${RGBD_PCH_BASE} <pcl/point_types.h> <pcl/point_cloud.h> <pcl/search/kdtree.h>
                 <pcl/kdtree/kdtree_flann.h>)

# rgbd_precompile(TARGET header...): the headers become TARGET's precompiled header (PRIVATE: nothing leaks
# to the targets that link it, so the layering and compile-fail tests see each file's own includes).
function(rgbd_precompile target)
  if(RGBD_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
