#include "harness/io/trajectory_io.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/tum_lists.hpp"

namespace rgbd {

std::string format_tum_pose(double stamp, const Pose& pose) {
  Eigen::Quaterniond q(pose.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // one canonical sign, so files diff cleanly
  const Eigen::Vector3d t = pose.translation();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", stamp, t.x(), t.y(), t.z(), q.x(), q.y(),
                q.z(), q.w());
  return buf;
}

std::string format_tum_trajectory(const Trajectory& traj) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& p : traj) out += format_tum_pose(p.stamp, p.pose);
  return out;
}

namespace {
bool parse_pose_fields(const std::vector<std::string>& f, double v[7]) {
  for (int i = 0; i < 7; ++i) {
    size_t used = 0;
    try {
      v[i] = std::stod(f[i], &used);
    } catch (const std::exception&) {
      return false;
    }
    if (used != f[i].size()) return false;
  }
  return true;
}
}  // namespace

Trajectory as_written(const Trajectory& traj) {
  Trajectory out;
  out.reserve(traj.size());
  for (const auto& p : traj) {
    std::istringstream line(format_tum_pose(p.stamp, p.pose));
    double s, v[7];
    line >> s >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6];
    out.push_back({s, pose_from_tum(v[0], v[1], v[2], v[3], v[4], v[5], v[6])});
  }
  return out;
}

Trajectory read_tum_trajectory(const std::string& path) {
  Trajectory out;
  for (const auto& e : read_tum_list(path, 7)) {
    double v[7];
    if (!parse_pose_fields(e.fields, v))
      throw InputError(path + ":" + std::to_string(e.line) + ": pose values are not numbers");
    bool finite = true;
    for (double x : v) finite = finite && !std::isnan(x);
    if (!finite) {
      std::cerr << "warning: " << path << ":" << e.line << ": NaN in pose, line skipped\n";
      continue;
    }
    if (v[3] == 0 && v[4] == 0 && v[5] == 0 && v[6] == 0) {
      std::cerr << "warning: " << path << ":" << e.line << ": zero quaternion, line skipped\n";
      continue;
    }
    out.push_back({e.stamp, pose_from_tum(v[0], v[1], v[2], v[3], v[4], v[5], v[6])});
  }
  return out;
}

}  // namespace rgbd
