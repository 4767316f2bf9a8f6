#include "harness/metrics/evaluate.hpp"

#include <cmath>
#include <cstdio>

#include "harness/io/trajectory_io.hpp"
#include "harness/metrics/ate.hpp"
#include "harness/metrics/rpe.hpp"

namespace rgbd {
namespace {

void line(std::string& out, const std::string& name, double v, const char* unit) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s %f%s%s\n", name.c_str(), v, *unit ? " " : "", unit);
  out += buf;
}

void stats(std::string& out, const std::string& prefix, const ErrorStats& s, double scale, const char* unit) {
  line(out, prefix + ".rmse", s.rmse * scale, unit);
  line(out, prefix + ".mean", s.mean * scale, unit);
  line(out, prefix + ".median", s.median * scale, unit);
  line(out, prefix + ".std", s.std * scale, unit);
  line(out, prefix + ".min", s.min * scale, unit);
  line(out, prefix + ".max", s.max * scale, unit);
}

}  // namespace

std::string evaluate_files(const std::string& groundtruth_path, const std::string& estimate_path) {
  const Trajectory gt = read_tum_trajectory(groundtruth_path), est = read_tum_trajectory(estimate_path);
  std::string out;
  const AteResult ate = compute_ate(gt, est);
  out += "ate.pairs " + std::to_string(ate.error.count) + "\n";
  stats(out, "ate", ate.error, 1.0, "m");
  for (const auto& [name, unit] :
       {std::pair{"rpe_frame", DeltaUnit::Frames}, std::pair{"rpe_second", DeltaUnit::Seconds}}) {
    const RpeResult r = compute_rpe(gt, est, 1.0, unit);
    out += std::string(name) + ".pairs " + std::to_string(r.trans.count) + "\n";
    stats(out, std::string(name) + ".trans", r.trans, 1.0, "m");
    stats(out, std::string(name) + ".rot", r.rot, 180.0 / M_PI, "deg");
  }
  return out;
}

}  // namespace rgbd
