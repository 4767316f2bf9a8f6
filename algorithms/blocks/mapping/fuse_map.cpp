#include "algorithms/blocks/mapping/fuse_map.hpp"

#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"

namespace rgbd::blocks {

MapFusion::Result MapFusion::fuse(const std::vector<Pose>& poses, const std::function<RgbdFrame(size_t)>& load,
                                  const Intrinsics& K) const {
  Result r;
  ColorCloud::Ptr model(new ColorCloud);
  bool any = false;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < poses.size(); ++i) {
    if (any && (poses[i].translation() - last).norm() <= setting.min_translation) continue;
    RgbdFrame frame;
    try {
      frame = load(i);
    } catch (const std::exception&) {
      continue;  // already reported as a failed frame by the run
    }
    const ColorCloud::Ptr cloud = rgbd_to_cloud(frame, K, setting.pixel_stride, setting.max_depth);
    const Eigen::Affine3f T = Eigen::Affine3f(poses[i].matrix().cast<float>());
    for (auto p : *cloud) {
      p.getVector3fMap() = T * p.getVector3fMap();
      model->push_back(p);
    }
    last = poses[i].translation();
    any = true;
    ++r.frames_fused;
    r.fused.push_back(i);
  }
  const ColorCloud::Ptr down = voxel_downsample(model, setting.voxel);
  r.points.reserve(down->size());
  for (const auto& p : *down) r.points.push_back({p.getVector3fMap(), p.r, p.g, p.b});
  return r;
}

}  // namespace rgbd::blocks
