#include "algorithms/blocks/matching/nearest_neighbour.hpp"

#include <cmath>

#include <pcl/kdtree/kdtree_flann.h>

namespace rgbd::blocks {
namespace {

bool finite(const pcl::FPFHSignature33& d) {
  for (float v : d.histogram)
    if (!std::isfinite(v)) return false;
  return true;
}

/// Copies finite descriptors and remembers their original indices.
FpfhCloud::Ptr finite_only(const FpfhCloud& in, std::vector<int>& index) {
  FpfhCloud::Ptr out(new FpfhCloud);
  for (size_t i = 0; i < in.size(); ++i)
    if (finite(in[i])) out->push_back(in[i]), index.push_back(int(i));
  return out;
}

}  // namespace

std::vector<Correspondence> match_fpfh(const FpfhCloud& source, const FpfhCloud& target, bool mutual) {
  std::vector<int> si, ti;
  const auto s = finite_only(source, si), t = finite_only(target, ti);
  std::vector<Correspondence> out;
  if (s->empty() || t->empty()) return out;
  pcl::KdTreeFLANN<pcl::FPFHSignature33> target_tree, source_tree;
  target_tree.setInputCloud(t);
  if (mutual) source_tree.setInputCloud(s);
  std::vector<int> k(1);
  std::vector<float> d(1);
  for (size_t i = 0; i < s->size(); ++i) {
    if (target_tree.nearestKSearch((*s)[i], 1, k, d) != 1) continue;
    const int j = k[0];
    const float dist = d[0];
    if (mutual && (source_tree.nearestKSearch((*t)[j], 1, k, d) != 1 || k[0] != int(i))) continue;
    out.push_back({si[i], ti[j], dist});
  }
  return out;
}

std::vector<Correspondence> match_xyz(const ColorCloud::ConstPtr& source, const ColorCloud::ConstPtr& target,
                                      double max_distance_m) {
  std::vector<Correspondence> out;
  if (source->empty() || target->empty()) return out;
  pcl::KdTreeFLANN<pcl::PointXYZRGB> tree;
  tree.setInputCloud(target);
  std::vector<int> k(1);
  std::vector<float> d(1);
  const float max_sq = float(max_distance_m * max_distance_m);
  for (size_t i = 0; i < source->size(); ++i)
    if (tree.nearestKSearch((*source)[i], 1, k, d) == 1 && d[0] <= max_sq) out.push_back({int(i), k[0], d[0]});
  return out;
}

}  // namespace rgbd::blocks
