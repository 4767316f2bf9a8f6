#include "apps/analysis/cloud_error.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"
#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/results/result_maps.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

}  // namespace

CloudError cloud_error(const Sequence& seq, const Trajectory& estimate, const CloudErrorSetting& o) {
  std::map<double, Pose> estimated;
  for (const auto& p : estimate) estimated[p.stamp] = p.pose;
  // The frames with both poses; the first of them anchors the estimate to the ground truth.
  std::vector<size_t> used;
  for (size_t i = 0; i < seq.frames.size(); ++i)
    if (seq.frames[i].gt_pose && estimated.count(seq.frames[i].stamp)) used.push_back(i);
  if (used.empty())
    throw InputError(seq.name + ": no estimated pose shares a stamp with a frame that has ground truth");
  const FrameSource& first = seq.frames[used.front()];
  const Pose anchor = *first.gt_pose * estimated.at(first.stamp).inverse();
  const Eigen::Matrix3d to_first_camera = first.gt_pose->rotation().transpose();

  CloudError out;
  Eigen::Vector3d sum_abs = Eigen::Vector3d::Zero();
  double sum_norm = 0, sum_sq = 0;
  for (size_t i : used) {
    const RgbdFrame frame = load_frame(seq, i);
    const Pose placed_estimated = anchor * estimated.at(seq.frames[i].stamp);
    const Pose& placed_true = *seq.frames[i].gt_pose;
    for (const Eigen::Vector3f& pf : depth_to_points(seq.intrinsics, frame.depth, o.pixel_stride, o.max_depth)) {
      const Eigen::Vector3d p = pf.cast<double>();
      const Eigen::Vector3d d = to_first_camera * (placed_estimated * p - placed_true * p);
      sum_abs += d.cwiseAbs();
      sum_norm += d.norm();
      sum_sq += d.squaredNorm();
      ++out.points;
    }
    ++out.frames;
  }
  if (out.points) {
    const double n = double(out.points);
    out.mean_abs = sum_abs / n;
    out.mean_norm = sum_norm / n;
    out.rms_norm = std::sqrt(sum_sq / n);
  }
  return out;
}

size_t cloud_error_report(const std::string& results_dir, const std::string& data_root, const CloudErrorSetting& o) {
  if (!fs::is_directory(results_dir)) throw InputError(results_dir + ": not a results folder");
  const auto runs = find_trajectories(results_dir);
  if (runs.empty()) throw InputError(results_dir + ": no trajectories (trajectories/*.txt); run an experiment first");
  std::vector<std::map<std::string, std::string>> rows;
  std::string md =
      "# Paper 004, sec. 7.2: error of the reconstructed cloud\n\n"
      "Every " +
      std::to_string(o.pixel_stride) + "th pixel (both directions) of every frame, depth up to " +
      format_cell(o.max_depth, 1) +
      " m, placed once with the estimated pose and once with the true pose, both anchored at "
      "the first frame; the error is the displacement between the two placements, in the first camera's axes "
      "(x right, y down, z along the view). The paper reports the average error in X and Y; how it measured "
      "it is not stated.\n\n";
  MarkdownTable table({"method", "dataset", "frames", "points", "mean abs dx [cm]", "mean abs dy [cm]",
                       "mean abs dz [cm]", "mean displacement [cm]", "RMS [cm]", "ATE RMSE [cm]"},
                      "llrrrrrrrr");
  size_t measured = 0;
  for_each_run_with_truth(
      results_dir, data_root,
      [&](const MapFile& run, const Sequence& seq, const Trajectory& estimate) {
        const CloudError e = cloud_error(seq, estimate, o);
        const double ate = compute_ate(seq.groundtruth, estimate).error.rmse;
        rows.push_back({{"method", run.method},
                        {"dataset", run.dataset},
                        {"frames", std::to_string(e.frames)},
                        {"points", std::to_string(e.points)},
                        {"mean_abs_dx_m", format_cell(e.mean_abs.x(), 5)},
                        {"mean_abs_dy_m", format_cell(e.mean_abs.y(), 5)},
                        {"mean_abs_dz_m", format_cell(e.mean_abs.z(), 5)},
                        {"mean_norm_m", format_cell(e.mean_norm, 5)},
                        {"rms_norm_m", format_cell(e.rms_norm, 5)},
                        {"ate_rmse_m", format_cell(ate, 5)}});
        table.row({run.method, run.dataset, std::to_string(e.frames), std::to_string(e.points),
                   format_cell(e.mean_abs.x() * 100, 2), format_cell(e.mean_abs.y() * 100, 2),
                   format_cell(e.mean_abs.z() * 100, 2), format_cell(e.mean_norm * 100, 2),
                   format_cell(e.rms_norm * 100, 2), format_cell(ate * 100, 2)});
        ++measured;
      },
      [&](const MapFile& run, const std::string& why) {
        std::cerr << "warning: " << run.trajectory << ": " << why << " (not measured)\n";
        table.row({run.method, run.dataset, "not measured: " + why, "", "", "", "", "", "", ""});
      });
  table.row({"paper 004 (published, hand-held Kinect)", "own room", "", "", "3.75", "2.77", "", "", "", ""});
  table.row({"paper 004 (published, around a car)", "own scene", "", "", "2.13", "1.85", "", "", "", ""});
  md += table.str();
  write_file_atomic(
      (fs::path(results_dir) / "cloud_error.csv").string(),
      to_csv(table_from_rows(rows, {"method", "dataset", "frames", "points", "mean_abs_dx_m", "mean_abs_dy_m",
                                    "mean_abs_dz_m", "mean_norm_m", "rms_norm_m", "ate_rmse_m"})));
  write_file_atomic((fs::path(results_dir) / "cloud_error.md").string(), md);
  return measured;
}

}  // namespace rgbd
