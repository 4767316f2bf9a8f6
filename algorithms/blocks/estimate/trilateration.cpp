#include "algorithms/blocks/estimate/trilateration.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace rgbd::blocks {

std::optional<Trilateration::Result> Trilateration::solve(const std::vector<Eigen::Vector2d>& p,
                                                          const std::vector<double>& d,
                                                          const std::optional<Eigen::Vector2d>& guess) const {
  const size_t n = p.size();
  if (n < 3 || d.size() != n) return std::nullopt;
  // Linearised eqs 3-5 (each minus the first).
  Eigen::MatrixXd A(n - 1, 2);
  Eigen::VectorXd b(n - 1);
  for (size_t i = 1; i < n; ++i) {
    A.row(long(i - 1)) = 2.0 * (p[i] - p[0]).transpose();
    b(long(i - 1)) = d[0] * d[0] - d[i] * d[i] + p[i].squaredNorm() - p[0].squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const bool collinear = s.size() < 2 || s(1) < 1e-3 * std::max(1.0, s(0));
  if (collinear && !guess) return std::nullopt;
  Eigen::Vector2d x = collinear ? *guess : Eigen::Vector2d(svd.solve(b));
  // Gauss-Newton on r_i = |p_i - x| - d_i.
  for (int it = 0; it < setting.refine_iterations; ++it) {
    Eigen::MatrixXd J(n, 2);
    Eigen::VectorXd r(n);
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d v = x - p[i];
      const double len = std::max(v.norm(), 1e-9);
      J.row(long(i)) = (v / len).transpose();
      r(long(i)) = len - d[i];
    }
    const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    x += step;
    if (step.norm() < 1e-9) break;
  }
  Result out;
  out.position = x;
  double sq = 0;
  for (size_t i = 0; i < n; ++i) sq += std::pow((p[i] - x).norm() - d[i], 2);
  out.rms_residual = std::sqrt(sq / double(n));
  return out;
}

}  // namespace rgbd::blocks
