#pragma once
// An optional capability of a registered method: placing the camera on the floor from the landmarks it
// recognises in one frame (paper 001's localisation, Tables I and II). The localisation analysis
// (apps/analysis/landmark_localisation.hpp) builds a method through the registry and asks it for this
// interface, so it names no method's type: any method that recognises and ranges landmarks can be judged.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "harness/core/frame.hpp"
#include "harness/core/intrinsics.hpp"
#include "harness/core/timing.hpp"

namespace rgbd {

/// A recognised landmark with its measured horizontal distance from the camera.
struct LandmarkRange {
  int id = 0;
  Eigen::Vector2d landmark_xy = Eigen::Vector2d::Zero();   ///< library position on the floor plane (m)
  Eigen::Vector2d normal_xy = Eigen::Vector2d::Zero();     ///< the side it faces, into the room
  Eigen::Vector3d camera_point = Eigen::Vector3d::Zero();  ///< landmark centre in the camera frame (m)
  double distance = 0;  ///< the floor-plane distance the position is computed from (m)
  int inliers = 0;
};

class LandmarkLocaliser {
 public:
  virtual ~LandmarkLocaliser() = default;
  /// The frame's recognised landmarks, each ranged from the depth image; empty without a landmark library
  /// (RegistrationMethod::begin_sequence gives it).
  virtual std::vector<LandmarkRange> range_landmarks(const RgbdFrame& frame, const Intrinsics& K,
                                                     StageTimes& times) const = 0;
  /// The floor position from the ranged landmarks (nullopt with too few, or no unique fix).
  virtual std::optional<Eigen::Vector2d> locate(const std::vector<LandmarkRange>& landmarks) const = 0;
};

}  // namespace rgbd
