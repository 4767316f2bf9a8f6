#pragma once
// Method `template_centroid_icp`: the template to copy when adding a method (docs/adding-a-method.md).
// Real but simple: back-project a subsampled depth image, start from the translation that aligns the
// two clouds' centroids, refine with one point-to-point ICP (Besl & McKay 1992, via PCL).
#include <vector>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "harness/method/method_base.hpp"

namespace rgbd {

/// What the method runs with: plain fields, each bound to a name in parameters().
struct CentroidIcpSetting {
  int pixel_stride = 8;    ///< use every n-th pixel in both directions (4800 points at 640x480)
  double max_depth = 4.0;  ///< metres; farther depth is noisier (sigma grows with z^2)
  blocks::IcpPointToPoint::Setting icp;
};

/// What the per-frame step keeps: the cloud (with its kd-tree) and its centroid.
struct CentroidIcpFrame : PreparedFrame {
  std::unique_ptr<blocks::IcpCloud> cloud;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

class CentroidIcp final : public ConfiguredMethod<CentroidIcp, CentroidIcpSetting, CentroidIcpFrame> {
 public:
  /// What the method is, then one line per parameter: name, field, documentation, where the default comes
  /// from, bounds.
  static const ParamTable<Setting>& parameters();
  using ConfiguredMethod::ConfiguredMethod;

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const override;
};

}  // namespace rgbd
