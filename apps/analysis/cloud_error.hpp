#pragma once
// Paper 004 sec. 7.2: the average error of the reconstructed point cloud along X and Y (published:
// 3.75 cm / 2.77 cm hand-held, 2.13 / 1.85 cm around a car). The paper does not say how it measured it;
// with ground truth we can measure it directly: every depth point of every frame is placed twice, once
// with the estimated pose and once with the true one, and the displacement between the two placements
// is that point's error. Both placements share the first frame (the map is anchored at it, as
// map_to_scene does for the meshes), so the error is the drift the registration put into the cloud.
// Displacements are expressed in the first camera's axes (x right, y down, z along the view), the frame a
// Kinect reconstruction is built in; mean |dx|, |dy|, |dz| and the mean length are reported.
// `rgbd-bench cloud-error RESULTS` does this for every method and dataset of a results folder with
// ground truth and writes cloud_error.md / cloud_error.csv, the published values beside.
#include <string>

#include <Eigen/Core>

#include "harness/core/trajectory.hpp"
#include "harness/io/dataset.hpp"

namespace rgbd {

struct CloudErrorSetting {
  int pixel_stride = 8;    ///< every k-th pixel in both directions (4.8k points per 640x480 frame)
  double max_depth = 4.0;  ///< m, beyond this Kinect depth is too noisy to be "the cloud"
};

struct CloudError {
  size_t frames = 0;  ///< frames with both an estimated and a true pose
  size_t points = 0;
  Eigen::Vector3d mean_abs = Eigen::Vector3d::Zero();  ///< m, mean |dx|, |dy|, |dz|, first camera's axes
  double mean_norm = 0;                                ///< m, mean displacement length
  double rms_norm = 0;                                 ///< m
};

/// The displacement of every sampled depth point between its estimated and true placement. InputError
/// if no estimated pose shares a stamp with a frame's ground truth; frames without either are skipped.
CloudError cloud_error(const Sequence& seq, const Trajectory& estimate, const CloudErrorSetting& setting = {});

/// Every method's first serial run on every dataset of the results folder that has ground truth; writes
/// cloud_error.csv and cloud_error.md there. Returns the number of runs measured.
size_t cloud_error_report(const std::string& results_dir, const std::string& data_root,
                          const CloudErrorSetting& setting = {});

}  // namespace rgbd
