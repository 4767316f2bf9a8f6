#pragma once
// Planted pose graphs and Open3D's answer for them: the sparse pose graph's test (tests/test_pose_graph.cpp)
// and its benchmark against Open3D (tests/benchmarks/bench_pose_graph.cpp) share them.
#include <algorithm>
#include <cmath>
#include <random>

#include <open3d/pipelines/registration/GlobalOptimization.h>
#include <open3d/pipelines/registration/PoseGraph.h>
#include <open3d/utility/Logging.h>

#include "algorithms/blocks/mapping/pose_graph.hpp"

namespace rgbd::planted {

using blocks::PoseGraphEdge;
using blocks::PoseGraphOptimiser;

inline Pose motion(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  if (axis_angle.norm() > 0) p.linear() = Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).matrix();
  p.translation() = t;
  return p;
}

/// Open3D's answer for the same graph and settings (reference node 0).
inline PoseGraphOptimiser::Result open3d_answer(const PoseGraphOptimiser& opt, const std::vector<Pose>& initial,
                                                const std::vector<PoseGraphEdge>& edges) {
  namespace o3r = open3d::pipelines::registration;
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  o3r::PoseGraph graph;
  for (const Pose& p : initial) graph.nodes_.emplace_back(p.matrix());
  for (const auto& e : edges)
    graph.edges_.emplace_back(int(e.source), int(e.target), e.T_target_source.matrix(), e.information, e.loop_closure,
                              1.0);
  const o3r::GlobalOptimizationOption option(opt.setting.max_correspondence_distance, opt.setting.edge_prune_threshold,
                                             opt.setting.preference_loop_closure, 0);
  o3r::GlobalOptimization(graph, o3r::GlobalOptimizationLevenbergMarquardt(),
                          o3r::GlobalOptimizationConvergenceCriteria(), option);
  PoseGraphOptimiser::Result r;
  for (const auto& n : graph.nodes_) {
    Pose p;
    p.matrix() = n.pose_;
    r.poses.push_back(p);
  }
  for (const auto& e : graph.edges_) r.loop_closures_kept += e.uncertain_;
  return r;
}

inline double largest_difference(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i].matrix() - b[i].matrix()).cwiseAbs().maxCoeff());
  return d;
}

struct PlantedGraph {
  std::vector<Pose> truth, chained;
  std::vector<PoseGraphEdge> edges;
};

/// A walk of `n` poses whose odometry carries noise and a bias; closures from every 5th node to the ones 10
/// and 20 before it, every `wrong_every`-th of them replaced by a wrong transform (metres and radians off).
inline PlantedGraph planted_graph(int n, int wrong_every, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 60; ++i) cloud.emplace_back(std::sin(i) * 2, std::cos(3 * i), 2 + 0.05 * i);
  const auto info = blocks::information_from_points(cloud);
  PlantedGraph g;
  g.truth.push_back(Pose::Identity());
  g.chained.push_back(Pose::Identity());
  for (int i = 1; i < n; ++i) {
    const Pose step = motion({0.02 * noise(rng), 0.15 + 0.02 * noise(rng), 0.02 * noise(rng)},
                             {0.2 + 0.01 * noise(rng), 0.01 * noise(rng), 0.05 * noise(rng)});
    g.truth.push_back(g.truth.back() * step);
    Pose measured = step * motion({0.003 * noise(rng), 0.003 * noise(rng), 0.003}, {0.01, 0.005 * noise(rng), 0});
    g.edges.push_back({size_t(i), size_t(i - 1), measured, info, false});
    g.chained.push_back(g.chained.back() * measured);
  }
  int closures = 0;
  for (int j = 10; j < n; j += 5)
    for (const int back : {10, 20}) {
      if (j - back < 0) continue;
      const size_t i = size_t(j - back);
      Pose measured = g.truth[i].inverse() * g.truth[size_t(j)];
      if (wrong_every > 0 && ++closures % wrong_every == 0) measured = measured * motion({0.8, 0.3, 0}, {1.5, -1, 0.5});
      g.edges.push_back({size_t(j), i, measured, info, true});
    }
  return g;
}

}  // namespace rgbd::planted
