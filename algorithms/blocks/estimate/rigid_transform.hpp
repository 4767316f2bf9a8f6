#pragma once
// Least-squares transforms between corresponding 3D point sets (dst_i ~ T src_i).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/core/pose.hpp"

namespace rgbd::blocks {

/// Rigid (rotation + translation, no scale) by Umeyama (PAMI 1991) / Kabsch, via Eigen::umeyama.
/// nullopt with `why` set if fewer than 3 pairs or the points are collinear.
std::optional<Pose> estimate_rigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                   std::string* why = nullptr);

/// General affine 3x4 [A | t] minimising sum |A src_i + t - dst_i|^2: all 12 entries of paper 002's
/// eq 10-12 matrix solved as one linear least-squares problem (column-pivoting QR). nullopt with `why`
/// if fewer than `min_pairs` pairs or the source points are (nearly) coplanar, where the 12 unknowns
/// are not determined.
std::optional<Eigen::Matrix<double, 3, 4>> estimate_affine(const std::vector<Eigen::Vector3d>& src,
                                                           const std::vector<Eigen::Vector3d>& dst, size_t min_pairs,
                                                           std::string* why = nullptr);

/// The rigid pose nearest an affine fit M = [A | t] of the pairs: R = the nearest rotation to A (polar
/// decomposition), and the translation refitted for R, mean(dst) - R mean(src), the least-squares
/// translation given R. (Keeping M's own t would add (A - R) mean(src): centimetres for a slightly
/// non-rigid A and points metres away.) `src` must not be empty.
Pose rigid_from_affine(const Eigen::Matrix<double, 3, 4>& M, const std::vector<Eigen::Vector3d>& src,
                       const std::vector<Eigen::Vector3d>& dst);

/// sqrt(smallest / largest eigenvalue) of the points' scatter: 0 for coplanar points, 1 for an isotropic
/// cloud. The affine model is ill-conditioned as this approaches the depth noise / scene size ratio.
double thinness(const std::vector<Eigen::Vector3d>& points);

/// Residuals |T src_i - dst_i| for a rigid or affine 3x4 map.
std::vector<double> residuals(const Eigen::Matrix<double, 3, 4>& M, const std::vector<Eigen::Vector3d>& src,
                              const std::vector<Eigen::Vector3d>& dst);

}  // namespace rgbd::blocks
