#include "algorithms/blocks/mapping/pose_graph.hpp"

#include <stdexcept>

#include <open3d/pipelines/registration/GlobalOptimization.h>
#include <open3d/pipelines/registration/PoseGraph.h>
#include <open3d/utility/Logging.h>

namespace rgbd::blocks {

Information information_from_points(const std::vector<Eigen::Vector3d>& pts) {
  Information I = Information::Zero();
  for (const auto& p : pts) {
    Eigen::Matrix<double, 3, 6> G;
    G << 0, p.z(), -p.y(), 1, 0, 0,
         -p.z(), 0, p.x(), 0, 1, 0,
         p.y(), -p.x(), 0, 0, 0, 1;
    I += G.transpose() * G;
  }
  return I;
}

PoseGraphOptimiser::Result PoseGraphOptimiser::optimise(const std::vector<Pose>& initial,
                                                        const std::vector<PoseGraphEdge>& edges) const {
  namespace o3r = open3d::pipelines::registration;
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  o3r::PoseGraph graph;
  for (const Pose& p : initial) graph.nodes_.emplace_back(p.matrix());
  for (const auto& e : edges) {
    if (e.source >= initial.size() || e.target >= initial.size())
      throw std::invalid_argument("pose graph: edge to a node that does not exist");
    // Open3D's edge: transformation from source to target, i.e. inv(pose_target) * pose_source.
    graph.edges_.emplace_back(int(e.source), int(e.target), e.T_target_source.matrix(), e.information,
                              /*uncertain=*/e.loop_closure, /*confidence=*/1.0);
  }
  const o3r::GlobalOptimizationOption option(setting.max_correspondence_distance, setting.edge_prune_threshold,
                                             setting.preference_loop_closure, /*reference_node=*/0);
  o3r::GlobalOptimization(graph, o3r::GlobalOptimizationLevenbergMarquardt(), o3r::GlobalOptimizationConvergenceCriteria(),
                          option);
  Result r;
  for (const auto& n : graph.nodes_) {
    Pose p;
    p.matrix() = n.pose_;
    r.poses.push_back(p);
  }
  for (const auto& e : graph.edges_) r.loop_closures_kept += e.uncertain_;
  return r;
}

}  // namespace rgbd::blocks
