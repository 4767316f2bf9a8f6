#include "harness/registry/exec_protocol.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/core/error.hpp"

namespace rgbd::protocol {

using nlohmann::json;

json to_json(const Intrinsics& K) {
  return json{{"fx", K.fx},
              {"fy", K.fy},
              {"cx", K.cx},
              {"cy", K.cy},
              {"width", K.width},
              {"height", K.height},
              {"distortion", std::vector<double>(K.distortion.begin(), K.distortion.end())},
              {"depth_scale", K.depth_scale},
              {"name", K.name}};
}

Intrinsics intrinsics_from_json(const json& j) {
  Intrinsics K;
  K.fx = j.at("fx"), K.fy = j.at("fy"), K.cx = j.at("cx"), K.cy = j.at("cy");
  K.width = j.at("width"), K.height = j.at("height");
  const auto d = j.at("distortion").get<std::vector<double>>();
  for (size_t i = 0; i < 5 && i < d.size(); ++i) K.distortion[i] = d[i];
  K.depth_scale = j.value("depth_scale", K.depth_scale);
  K.name = j.value("name", K.name);
  return K;
}

json to_json(const Pose& T) {
  json a = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(T.matrix()(r, c));
  return a;
}

Pose pose_from_json(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 16) throw InputError(what + ": a pose is 16 numbers (4x4, row-major)");
  Pose T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const json& v = j[size_t(4 * r + c)];
      if (!v.is_number()) throw InputError(what + ": pose element " + std::to_string(4 * r + c) + " is not a number");
      const double x = v.get<double>();
      if (!std::isfinite(x)) throw InputError(what + ": pose element " + std::to_string(4 * r + c) + " is not finite");
      T.matrix()(r, c) = x;
    }
  return T;
}

std::string rigidity_error(const Pose& T) {
  const Eigen::Matrix4d& m = T.matrix();
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double last = (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
  std::ostringstream s;
  s.precision(3);
  if (orth > kRigidTolerance)
    s << "not a rigid transform: |R^T R - I| = " << orth;
  else if (R.determinant() < 0)
    s << "not a rigid transform: a reflection (det R = " << R.determinant() << ")";
  else if (last > kRigidTolerance)
    s << "not a rigid transform: last row is not 0 0 0 1";
  return s.str();
}

json to_json(const ParamSpec& p) {
  auto bound = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return json{{"name", p.name},          {"type", type_name(p.type)},  {"default", p.default_value},
              {"help", p.help},          {"choices", p.choices},       {"lo", bound(p.range.lo)},
              {"hi", bound(p.range.hi)}, {"lo_open", p.range.lo_open}, {"tuned_on", p.tuned_on}};
}

ParamSpec param_from_json(const json& j, const std::string& method) {
  ParamSpec p;
  p.name = j.at("name").get<std::string>();
  const std::string type = j.value("type", "double");
  const auto known = type_from_name(type);
  if (!known) throw ConfigError("method '" + method + "': parameter '" + p.name + "' has unknown type '" + type + "'");
  p.type = *known;
  const json& d = j.value("default", json(""));
  p.default_value = d.is_string() ? d.get<std::string>() : d.dump();
  p.help = j.value("help", "");
  p.choices = j.value("choices", std::vector<std::string>{});
  if (j.contains("lo") && j["lo"].is_number()) p.range.lo = j["lo"];
  if (j.contains("hi") && j["hi"].is_number()) p.range.hi = j["hi"];
  p.range.lo_open = j.value("lo_open", false);
  p.tuned_on = j.value("tuned_on", "");
  return p;
}

json to_json(const std::vector<std::pair<std::string, double>>& named) {
  json o = json::object();
  for (const auto& [k, v] : named) o[k] = v;
  return o;
}

std::vector<std::pair<std::string, double>> named_from_json(const json& j) {
  std::vector<std::pair<std::string, double>> out;
  if (!j.is_object()) return out;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.value().is_number()) out.emplace_back(it.key(), it.value().get<double>());
  return out;
}

json write_image(const cv::Mat& image, const std::string& path) {
  const bool colour = image.type() == CV_8UC3;
  json j{{"path", path},
         {"width", image.cols},
         {"height", image.rows},
         {"type", colour ? "bgr8" : "depth_f32"},
         {"stride", image.cols * int(image.elemSize())}};
  std::ofstream out(path, std::ios::binary);
  for (int r = 0; r < image.rows; ++r)
    out.write(reinterpret_cast<const char*>(image.ptr(r)), std::streamsize(image.cols * image.elemSize()));
  if (!out) throw InputError("exec method: cannot write the frame to " + path);
  return j;
}

cv::Mat read_image(const json& j) {
  const std::string path = j.at("path");
  const int w = j.at("width"), h = j.at("height");
  const std::string type = j.at("type");
  const int cv_type = type == "bgr8" ? CV_8UC3 : type == "depth_f32" ? CV_32FC1 : -1;
  if (cv_type < 0 || w <= 0 || h <= 0) throw InputError(path + ": unknown image type '" + type + "' or size");
  cv::Mat m(h, w, cv_type);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(m.data), std::streamsize(m.total() * m.elemSize()));
  if (!in || in.gcount() != std::streamsize(m.total() * m.elemSize()))
    throw InputError(path + ": shorter than " + std::to_string(w) + " x " + std::to_string(h) + " " + type);
  return m;
}

json parse_answer(const std::string& line, const std::string& request) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    std::string start = line.substr(0, 60);
    for (char& c : start)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    throw InputError("unreadable answer to " + request + " (not a JSON object): '" + start +
                     (line.size() > 60 ? "...'" : "'"));
  }
  return j;
}

}  // namespace rgbd::protocol
