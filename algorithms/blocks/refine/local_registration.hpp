#pragma once
// What the PCL local registration blocks (point-to-point ICP, point-to-plane ICP, GICP) share: their
// stopping criteria and the result they report, with inliers counted the same way for every library.
#include "harness/core/pose.hpp"

namespace rgbd::blocks {

struct LocalRegistrationSetting {
  double max_correspondence_distance = 0.05;  ///< metres; also the inlier distance reported
  int max_iterations = 30;
  double transformation_epsilon = 1e-6;  ///< PCL: squared change of the transform between iterations
  double euclidean_fitness_epsilon = 1e-8;
};

struct LocalRegistrationResult {
  Pose transform = Pose::Identity();  ///< target ~ transform * source
  bool converged = false;             ///< PCL's own verdict, reported, never trusted
  int inliers = 0;  ///< source points within max_correspondence_distance of the target after alignment
  double rmse = 0;  ///< RMS distance of those inliers (m)
  /// PCL's getFitnessScore() with its default range: mean squared distance of every source point to its
  /// nearest target point (m^2), outliers included (paper 001's acceptance test reads this)
  double fitness_score = 0;
};

}  // namespace rgbd::blocks
