#include "algorithms/template/centroid_icp.hpp"

#include <cmath>

#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {

const ParamTable<CentroidIcp::Setting>& CentroidIcp::parameters() {
  static const auto table =
      ParamTable<Setting>({"template_centroid_icp", "template method: centroid alignment, then one point-to-point ICP",
                           "Besl & McKay, PAMI 1992 (ICP); the template of docs/adding-a-method.md"})
          .add("pixel_stride", RGBD_FIELD(pixel_stride), "use every n-th depth pixel in both directions",
               tuned::kDesign, Range::at_least(1))
          .add("max_depth", RGBD_FIELD(max_depth), "ignore depth beyond this (metres)", tuned::kDesign, Range::above(0))
          .add("max_correspondence_distance", RGBD_FIELD(icp.max_correspondence_distance), "ICP pairing distance (m)",
               tuned::kDesign, Range::above(0))
          .add("max_iterations", RGBD_FIELD(icp.max_iterations), "ICP iterations", tuned::kDesign, Range::at_least(0));
  return table;
}

std::unique_ptr<PreparedFrame> CentroidIcp::prepare(const RgbdFrame& frame, const Intrinsics& K,
                                                    StageTimes& times) const {
  auto out = std::make_unique<CentroidIcpFrame>();
  std::vector<Eigen::Vector3f> points;
  {
    ScopedStage stage(times, "cloud");
    points = depth_to_points(K, frame.depth, setting_.pixel_stride, setting_.max_depth);
    for (const auto& p : points) out->centroid += p.cast<double>();
    if (!points.empty()) out->centroid /= double(points.size());
  }
  {
    ScopedStage stage(times, "kdtree");
    out->cloud = std::make_unique<blocks::IcpCloud>(points);
  }
  out->keypoints = points.size();
  return out;
}

PairResult CentroidIcp::register_frames(const Frame& target, const Frame& source, const PairContext&) const {
  PairResult r;
  if (source.cloud->size() < 3 || target.cloud->size() < 3) {
    r.failure = "too few points with valid depth (" + std::to_string(source.cloud->size()) + ", " +
                std::to_string(target.cloud->size()) + ")";
    return r;
  }
  Pose guess = Pose::Identity();
  guess.translation() = target.centroid - source.centroid;  // centroid alignment
  ScopedStage stage(r.times, "icp");
  const auto icp = blocks::IcpPointToPoint{setting_.icp}.align(*source.cloud, *target.cloud, guess);
  r.T_target_source = icp.transform;
  r.fitness = icp.rmse;
  r.matches = int(source.cloud->size());
  r.ok = icp.converged;
  if (!r.ok) r.failure = "ICP did not converge";
  return r;
}

}  // namespace rgbd
