#pragma once
// Conversions between the C structs of rgbd_bench_plugin.h and the C++ method interface, shared by the
// host (harness/registry/plugin_method.cpp) and the plug-in side (export.hpp), so both read a struct the
// same way. Header-only: a plug-in compiles it with its own compiler.
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/core/timing.hpp"
#include "harness/method/params.hpp"
#include "harness/method/plugin/rgbd_bench_plugin.h"

namespace rgbd::plugin {

/// 4x4 row-major, the ABI's order.
inline void to_c(const Pose& pose, double out[16]) {
  const Eigen::Matrix4d m = pose.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[4 * r + c] = m(r, c);
}
inline Pose from_c(const double in[16]) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = in[4 * r + c];
  Pose p;
  p.matrix() = m;
  return p;
}

/// The C view of an Intrinsics; `name` points into `K`, which must outlive it.
inline rgbd_intrinsics to_c(const Intrinsics& K) {
  rgbd_intrinsics c{};
  c.fx = K.fx, c.fy = K.fy, c.cx = K.cx, c.cy = K.cy;
  for (int i = 0; i < 5; ++i) c.distortion[i] = K.distortion[size_t(i)];
  c.depth_scale = K.depth_scale;
  c.width = K.width, c.height = K.height;
  c.name = K.name.c_str();
  return c;
}
inline Intrinsics from_c(const rgbd_intrinsics& c) {
  Intrinsics K;
  K.fx = c.fx, K.fy = c.fy, K.cx = c.cx, K.cy = c.cy;
  for (int i = 0; i < 5; ++i) K.distortion[size_t(i)] = c.distortion[i];
  K.depth_scale = c.depth_scale;
  K.width = c.width, K.height = c.height;
  K.name = c.name ? c.name : "";
  return K;
}

/// Named values (counts or stage times) in a form the ABI can point at: the strings and the C array live
/// here, as long as this object.
template <class CItem>
struct NamedArray {
  std::vector<std::string> names;
  std::vector<CItem> items;

  void assign(const std::vector<std::pair<std::string, double>>& values) {
    names.clear();
    items.clear();
    names.reserve(values.size());
    for (const auto& kv : values) names.push_back(kv.first);
    for (size_t i = 0; i < values.size(); ++i) items.push_back(CItem{names[i].c_str(), values[i].second});
  }
};
using CountArray = NamedArray<rgbd_count>;
using TimeArray = NamedArray<rgbd_stage_time>;

inline std::vector<std::pair<std::string, double>> counts_from_c(size_t n, const rgbd_count* items) {
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < n; ++i) out.emplace_back(items[i].name ? items[i].name : "?", items[i].value);
  return out;
}
inline StageTimes times_from_c(size_t n, const rgbd_stage_time* items) {
  StageTimes t;
  for (size_t i = 0; i < n; ++i) t.add(items[i].stage ? items[i].stage : "?", items[i].ms);
  return t;
}

/// A parameter table in C form, with the strings it points at.
struct ParamArray {
  std::vector<ParamSpec> specs;  ///< owns the strings
  std::vector<std::string> choices;
  std::vector<rgbd_param_spec> items;

  explicit ParamArray(std::vector<ParamSpec> s) : specs(std::move(s)) {
    for (const auto& p : specs) {
      std::string joined;
      for (const auto& c : p.choices) joined += (joined.empty() ? "" : ",") + c;
      choices.push_back(joined);
    }
    for (size_t i = 0; i < specs.size(); ++i) {
      const ParamSpec& p = specs[i];
      items.push_back(rgbd_param_spec{p.name.c_str(), type_name(p.type), p.default_value.c_str(), p.help.c_str(),
                                      choices[i].c_str(), p.range.lo, p.range.hi, p.range.lo_open ? 1 : 0,
                                      p.tuned_on.c_str()});
    }
  }
};

/// The host's reading of a plug-in's parameter; ConfigError on an unknown type.
inline ParamSpec spec_from_c(const rgbd_param_spec& c, const std::string& method) {
  ParamSpec p;
  p.name = c.name ? c.name : "";
  const std::string type = c.type ? c.type : "";
  const auto known = type_from_name(type);
  if (!known || p.name.empty())
    throw ConfigError("plug-in method '" + method + "': parameter '" + p.name + "' has unknown type '" + type + "'");
  p.type = *known;
  p.default_value = c.default_value ? c.default_value : "";
  p.help = c.help ? c.help : "";
  const std::string choices = c.choices ? c.choices : "";
  for (size_t start = 0; start < choices.size();) {
    const size_t comma = std::min(choices.find(',', start), choices.size());
    p.choices.push_back(choices.substr(start, comma - start));
    start = comma + 1;
  }
  p.range.lo = c.lo, p.range.hi = c.hi, p.range.lo_open = c.lo_open != 0;
  p.tuned_on = c.tuned_on ? c.tuned_on : "";
  return p;
}

}  // namespace rgbd::plugin
