#pragma once
// A mesh judged against its references: uniform samples of its surface, nearest-neighbour distances in both
// directions (blocks/meshing/nearest_distance.hpp), the field's scores and their block-bootstrap intervals
// (harness/metrics/reconstruction.hpp), and each vertex's distance to its reference (the heatmaps'
// `error_m`). A group is the meshes of one map judged against the same references: their intervals come
// from the same block draws, so the difference of two meshers is a paired comparison.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/blocks/meshing/nearest_distance.hpp"
#include "algorithms/blocks/meshing/surface_mesh.hpp"
#include "harness/metrics/reconstruction.hpp"

namespace rgbd {

/// A reference surface as points, with the tree its distances are found in. `prefix` names its columns in
/// mesh_stats.csv: ref (the map's own reference), all (the every-frame reference), true (the seen true surface).
/// `accuracy` false: completion only (the every-frame reference holds frames the map never fused, so the
/// distance to it says nothing about the map's accuracy): no precision or F-score either.
struct JudgeReference {
  std::string prefix;
  std::vector<Eigen::Vector3d> points;
  std::shared_ptr<blocks::NearestPoints> tree;
  bool accuracy = true;
};
JudgeReference judge_reference(const std::string& prefix, std::vector<Eigen::Vector3d> points, bool accuracy = true);
std::vector<Eigen::Vector3d> positions(const std::vector<ColoredPoint>& points);

struct JudgedMesh {
  std::vector<Eigen::Vector3d> samples;           ///< dense: what completion's distances reach
  std::vector<Eigen::Vector3d> accuracy_samples;  ///< the first of them: what accuracy's distances start from
  std::vector<std::vector<double>> accuracy_m, completion_m;  ///< per reference, in the references' order
  std::vector<ReconstructionScores> scores;                   ///< per reference
  std::vector<float> vertex_error_m;  ///< each vertex's distance to the first reference's points
  double seconds = 0;                 ///< sampling, trees and distances
};

/// Completion measures distances to the mesh's samples, so their spacing biases it: they are dense.
/// Accuracy measures distances from its samples, whose number only sets its statistical precision: a quarter
/// of them serve.
struct JudgeSetting {
  double samples_per_m2 = 20000;
  double accuracy_samples_per_m2 = 5000;
  uint64_t seed = 1;
  int threads = 1;
};

/// Samples `mesh` (area x samples_per_m2 points, seeded) and measures it against every reference.
JudgedMesh judge_mesh(const blocks::SurfaceMesh& mesh, const std::vector<JudgeReference>& references,
                      const JudgeSetting& setting);

struct GroupIntervals {
  std::vector<ReconstructionBootstrap> per_reference;  ///< per reference: intervals of each mesh, and of the pairs
  double seconds = 0;
};

/// The block bootstrap of every reference's scores over the meshes of one group, with the pairs' differences.
GroupIntervals group_intervals(const std::vector<const JudgedMesh*>& meshes,
                               const std::vector<JudgeReference>& references,
                               const std::vector<std::pair<size_t, size_t>>& pairs, double block_m, int resamples,
                               uint64_t seed);

/// The mesh_stats.csv columns of one mesh's scores against one reference, with their intervals (completion's
/// alone for a reference without accuracy).
std::map<std::string, std::string> score_columns(const JudgeReference& reference, const ReconstructionScores& s,
                                                 const ScoreIntervals& interval);

}  // namespace rgbd
