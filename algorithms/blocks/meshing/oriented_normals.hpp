#pragma once
// Normals of a fused map for Poisson reconstruction: CGAL's jet estimation (Cazals & Pouget, "Estimating
// differential quantities using polynomial fitting of osculating jets", SGP 2003), then each normal is
// flipped to face a camera that saw the point. The poses are known, so the orientation needs none of the
// propagation heuristics (minimum spanning tree) that unknown viewpoints would.
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"
#include "harness/io/ply_writer.hpp"

namespace rgbd::blocks {

/// A camera's field of view for deciding which cameras saw a point (no occlusion test: a fused map
/// keeps only surfaces some camera saw, and the nearest camera whose frustum holds the point is on the
/// visible side of that surface for the indoor scenes here).
struct ViewFrustum {
  double half_fov_x_deg = 29.0;  ///< Kinect v1 / Xtion: 58 x 45 degrees
  double half_fov_y_deg = 22.5;
  double max_depth = 4.0;  ///< m, as the map fusion's depth cut
};

/// For each point, the centre of the nearest camera (camera-to-world poses, optical axis +z) whose
/// frustum contains it; the nearest camera centre where none does. Empty `cameras`: std::invalid_argument.
std::vector<Eigen::Vector3f> viewpoints_for(const std::vector<ColoredPoint>& points, const std::vector<Pose>& cameras,
                                            const ViewFrustum& frustum = {});

struct JetNormals {
  struct Setting {
    unsigned neighbours = 18;  ///< k of the jet fit; CGAL's normal estimation example uses 18
  };
  Setting setting;

  /// Unit normals, normal i facing viewpoints[i]. Fewer than `neighbours` + 1 points: std::invalid_argument.
  std::vector<Eigen::Vector3f> estimate(const std::vector<ColoredPoint>& points,
                                        const std::vector<Eigen::Vector3f>& viewpoints) const;
};

}  // namespace rgbd::blocks
