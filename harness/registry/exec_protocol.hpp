#pragma once
// The subprocess protocol (docs/external-methods.md), the messages both sides read and write: the
// harness's ExecMethod (exec_method.cpp) and `rgbd-bench serve`, which serves any in-tree or plug-in
// method through it (exec_server.cpp). JSON objects, one per line; numbers are written in the shortest
// form that parses back to the same double, so poses and intrinsics cross the boundary exactly.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "harness/core/intrinsics.hpp"
#include "harness/core/pose.hpp"
#include "harness/core/timing.hpp"
#include "harness/method/params.hpp"

namespace rgbd::protocol {

inline constexpr int kVersion = 1;

nlohmann::json to_json(const Intrinsics& K);
Intrinsics intrinsics_from_json(const nlohmann::json& j);

/// 16 numbers, row-major.
nlohmann::json to_json(const Pose& T);
/// InputError unless `j` is 16 finite numbers; does not check rigidity (see rigidity_error).
Pose pose_from_json(const nlohmann::json& j, const std::string& what);
/// How far from orthonormal (max |R^T R - I|) and from a last row 0 0 0 1 a rigid transform may be: a
/// rotation computed in float (PCL's ICP) is off by up to ~1e-5; a wrong matrix by far more.
inline constexpr double kRigidTolerance = 1e-4;
/// "" for a rigid transform (orthonormal rotation with det +1, last row 0 0 0 1, to kRigidTolerance),
/// else why not.
std::string rigidity_error(const Pose& T);

nlohmann::json to_json(const ParamSpec& p);
ParamSpec param_from_json(const nlohmann::json& j, const std::string& method);

nlohmann::json to_json(const std::vector<std::pair<std::string, double>>& named);
std::vector<std::pair<std::string, double>> named_from_json(const nlohmann::json& j);

/// An image handed to the child: a file of raw rows (width x height, no padding), and its description.
/// type "bgr8": 3 bytes per pixel, OpenCV's B, G, R order; "depth_f32": little-endian float metres, 0 invalid.
nlohmann::json write_image(const cv::Mat& image, const std::string& path);
/// Reads what write_image wrote; InputError naming the file when it does not match its description.
cv::Mat read_image(const nlohmann::json& j);

/// Parses one answer line; InputError (quoting the start of the line) when it is not a JSON object.
nlohmann::json parse_answer(const std::string& line, const std::string& request);

}  // namespace rgbd::protocol
