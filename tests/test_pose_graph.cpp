// The sparse pose graph (algorithms/blocks/mapping/pose_graph.hpp) against Open3D's GlobalOptimization with
// Levenberg-Marquardt, the dense solver it replaces, on graphs with drift, good and wrong loop closures: the
// same poses to 1e-9 and the same closures kept. And the known answers: consistent measurements are a fixed
// point, node 0 stays where it started, a graph in pieces is returned as it came.
#include <gtest/gtest.h>

#include "tests/planted_pose_graph.hpp"

namespace rgbd {
namespace {

using namespace planted;

TEST(PoseGraph, TheSparseSolverGivesOpen3DsPosesAndKeepsItsClosures) {
  const PoseGraphOptimiser opt;
  for (const auto& [n, wrong_every, seed] : {std::tuple{12, 0, 1u}, {40, 4, 2u}, {120, 3, 3u}, {200, 7, 4u}}) {
    const PlantedGraph g = planted_graph(n, wrong_every, seed);
    const auto ours = opt.optimise(g.chained, g.edges);
    const auto theirs = open3d_answer(opt, g.chained, g.edges);
    ASSERT_EQ(ours.poses.size(), theirs.poses.size());
    EXPECT_LT(largest_difference(ours.poses, theirs.poses), 1e-9) << n << " nodes";
    EXPECT_EQ(ours.loop_closures_kept, theirs.loop_closures_kept) << n << " nodes";
    EXPECT_LT(largest_difference(ours.poses, g.truth), largest_difference(g.chained, g.truth)) << n << " nodes";
  }
}

TEST(PoseGraph, ConsistentMeasurementsAreAFixedPointAndNodeZeroStays) {
  PlantedGraph g = planted_graph(30, 0, 5);
  for (auto& e : g.edges) e.T_target_source = g.truth[e.target].inverse() * g.truth[e.source];
  const Pose shift = motion({0.1, 0.2, 0.3}, {1, 2, 3});
  std::vector<Pose> initial;
  for (const Pose& p : g.truth) initial.push_back(shift * p);
  const auto r = PoseGraphOptimiser{}.optimise(initial, g.edges);
  EXPECT_LT(largest_difference(r.poses, initial), 1e-12);
  EXPECT_LT((r.poses.front().matrix() - initial.front().matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PoseGraph, AGraphInPiecesIsReturnedAsItCame) {
  const PlantedGraph g = planted_graph(10, 0, 6);
  std::vector<PoseGraphEdge> cut;
  for (const auto& e : g.edges)
    if (!(e.source == 5 && e.target == 4) && std::max(e.source, e.target) < 5) cut.push_back(e);
  const auto r = PoseGraphOptimiser{}.optimise(g.chained, cut);
  EXPECT_EQ(largest_difference(r.poses, g.chained), 0.0);
}

}  // namespace
}  // namespace rgbd
