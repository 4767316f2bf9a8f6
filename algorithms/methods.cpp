// The registry list: every method rgbd-bench ships, one line each. Adding a method = a folder under
// algorithms/ and one line here (see README, "Adding a method").
#include "algorithms/methods.hpp"

#include "algorithms/baselines/open3d_baselines.hpp"
#include "algorithms/baselines/pcl_baselines.hpp"
#include "algorithms/harris_surf_constrained/harris_surf_constrained.hpp"
#include "algorithms/micp/micp.hpp"
#include "algorithms/sift_fpfh_icp/sift_fpfh_icp.hpp"
#include "algorithms/sift_projection/sift_projection.hpp"
#include "algorithms/surf_ndt/surf_ndt.hpp"
#include "algorithms/template/centroid_icp.hpp"

namespace rgbd {

void register_builtin_methods(Registry& registry) {
  registry.add<SiftProjection>();
  registry.add<SiftFpfhIcp>();
  registry.add<SurfNdt>();
  registry.add<HarrisSurfConstrained>();
  registry.add<Micp>();
  registry.add<CentroidIcp>();
  // Baselines: the libraries a researcher would use instead.
  registry.add<Open3dRgbdOdometry>();
  registry.add<Open3dIcpPointToPlane>();
  registry.add<Open3dColoredIcp>();
  registry.add<Open3dFpfhRansacIcp>();
  registry.add<Open3dFgr>();
  registry.add<PclIcpPointToPoint>();
  registry.add<PclIcpPointToPlane>();
  registry.add<PclGicp>();
  registry.add<PclNdt>();
}

}  // namespace rgbd
