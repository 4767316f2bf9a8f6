#pragma once
// Fast Point Feature Histograms (Rusu, Blodow, Beetz, ICRA 2009; pcl::FPFHEstimationOMP) at keypoints,
// computed over a search surface (the full filtered cloud) with its normals.
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

/// One 33-bin descriptor per keypoint. radius_m must exceed the normal radius (Rusu 2009). One thread,
/// for the same reason as estimate_normals.
FpfhCloud::Ptr compute_fpfh(const ColorCloud::ConstPtr& keypoints, const ColorCloud::ConstPtr& surface,
                            const NormalCloud::ConstPtr& surface_normals, double radius_m);

}  // namespace rgbd::blocks
