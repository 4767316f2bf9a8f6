#pragma once
// Method `template_centroid_icp`: the template to copy when adding a method (docs/adding-a-method.md).
// Real but simple: back-project a subsampled depth image, start from the translation that aligns the
// two clouds' centroids, refine with one point-to-point ICP (Besl & McKay 1992, via PCL).
#include <vector>

#include "algorithms/blocks/refine/icp_point_to_point.hpp"
#include "harness/method/method.hpp"
#include "harness/method/params.hpp"

namespace rgbd {

class CentroidIcp final : public RegistrationMethod {
 public:
  static constexpr const char* kKey = "template_centroid_icp";
  static constexpr const char* kSummary = "template method: centroid alignment, then one point-to-point ICP";
  static constexpr const char* kPaper = "Besl & McKay, PAMI 1992 (ICP); the template of docs/adding-a-method.md";

  struct Setting {
    int pixel_stride = 8;   ///< use every n-th pixel in both directions (4800 points at 640x480)
    double max_depth = 4.0; ///< metres; farther depth is noisier (sigma grows with z^2)
    blocks::IcpPointToPoint::Setting icp;
  };

  /// One line per parameter: name, field, documentation, where the default comes from, bounds.
  static const ParamTable<Setting>& parameters();
  CentroidIcp() : CentroidIcp(Setting{}) {}
  explicit CentroidIcp(Setting setting) : setting_(parameters().validated(std::move(setting))) {}

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const override;
  PairResult register_pair(const PreparedFrame& target, const PreparedFrame& source,
                           const PairContext& ctx) const override;

 private:
  Setting setting_;
};

}  // namespace rgbd
