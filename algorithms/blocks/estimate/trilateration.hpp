#pragma once
// Position in the floor plane from distances to known landmarks (paper 001 eqs 3-5):
//   (x_i - x)^2 + (y_i - y)^2 = d_i^2,  i = 1..n, n >= 3.
// Subtracting the first equation from the others removes the quadratic terms and leaves a linear
// system 2 (x_i - x_1) x + 2 (y_i - y_1) y = d_1^2 - d_i^2 + |p_i|^2 - |p_1|^2, solved by least squares
// (the paper's three circles rarely meet in one point with measured distances); Gauss-Newton steps on
// the original residuals r_i = |p_i - (x, y)| - d_i then refine it, so every landmark weighs the same.
// Landmarks on one line (three posters on one wall) leave two mirror-image solutions and a singular
// linear system; given a guess on the right side (the room side of the wall), Gauss-Newton from the
// guess finds the solution on that side.
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace rgbd::blocks {

struct Trilateration {
  struct Setting {
    int refine_iterations = 10;
  };
  struct Result {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double rms_residual = 0;  ///< m, RMS of |p_i - position| - d_i
  };
  Setting setting;

  /// nullopt with fewer than 3 landmarks, or when they are (nearly) collinear and no guess is given.
  std::optional<Result> solve(const std::vector<Eigen::Vector2d>& landmarks, const std::vector<double>& distances,
                              const std::optional<Eigen::Vector2d>& guess = std::nullopt) const;
};

}  // namespace rgbd::blocks
