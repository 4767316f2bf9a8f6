#include "harness/synth/camera_paths.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "harness/core/error.hpp"

namespace rgbd::synth {

bool is_camera_path(const std::string& name) {
  return name == "handheld" || name == "robot" || name == "rotate" || name == "desk" || name == "scan";
}

Pose look_along(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward, double roll) {
  const Eigen::Vector3d f = forward.normalized(), up(0, 0, 1);
  const Eigen::Vector3d right = f.cross(up).normalized();
  const Eigen::Vector3d down = f.cross(right);
  Pose T = Pose::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = f;
  T.linear() = T.linear() * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = eye;
  return T;
}

namespace {

/// The pose at time t (s) on the path; `turn` is the fraction of the full turn of "rotate" done by then.
Pose pose_on_path(const std::string& name, const SceneConfig& room, double t, double turn, uint64_t seed) {
  cv::RNG rng(seed * 2654435761ULL + 17);
  const double phase[6] = {rng.uniform(0.0, 2 * M_PI), rng.uniform(0.0, 2 * M_PI), rng.uniform(0.0, 2 * M_PI),
                           rng.uniform(0.0, 2 * M_PI), rng.uniform(0.0, 2 * M_PI), rng.uniform(0.0, 2 * M_PI)};
  const double yaw0 = rng.uniform(0.0, 2 * M_PI);
  const Eigen::Vector3d centre(room.width / 2, room.length / 2, 0);
  if (name == "handheld") {
    const Eigen::Vector3d eye = centre + Eigen::Vector3d(0.4 * std::sin(2 * M_PI * 0.09 * t + phase[0]),
                                                         0.5 * std::sin(2 * M_PI * 0.07 * t + phase[1]),
                                                         1.4 + 0.08 * std::sin(2 * M_PI * 0.23 * t + phase[2]));
    const double yaw = yaw0 + 0.35 * t + 0.25 * std::sin(2 * M_PI * 0.11 * t + phase[3]);
    const double pitch = -0.12 + 0.1 * std::sin(2 * M_PI * 0.13 * t + phase[4]);
    const double roll = 0.05 * std::sin(2 * M_PI * 0.19 * t + phase[5]);
    const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), std::sin(pitch));
    return look_along(eye, fwd, roll);
  }
  if (name == "desk") {  // fr1/xyz's motion: along x, y, z over a desk, the gaze not held on one point
    // Speeds of the part of fr1/xyz it stands in for: TUM's published means over the whole recording
    // (0.244 m/s, 8.9 deg/s) are slower than its first 240 frames, the frames in shared/datasets. On the
    // tune half (frames 0-119) a stride-5 pair moves a median 6.1 cm and 2.4 deg; the path at the published
    // means moved 4.3 cm and 1.5 deg, so its clock runs `pace` times faster.
    const double pace = 1.3, tt = pace * t;
    const Eigen::Vector3d desk = desk_centre(room);
    // Where it stands: 0.8 m in front of the desk centre, 1.5 m up (0.76 m above the top). At 1 m (generator
    // 7) 29% of the valid depth lay within 1 m and 19% beyond 3 m, where fr1/xyz's tune half has 47% and
    // 4.4%: the methods got a farther, noisier cloud. On tune seeds 1-4 this stance, in the 7 x 6.5 m room
    // experiments/realism.yaml films, raises the histogram intersection of the depth with fr1/xyz's from
    // 0.738 to 0.910 (results/tuning/desk_path/tuning.md, "Where it stands").
    const Eigen::Vector3d eye_mean(room.width / 2, desk.y() - 0.8, 1.5);
    const Eigen::Vector3d eye = eye_mean + Eigen::Vector3d(0.22 * std::sin(2 * M_PI * 0.22 * tt + phase[0]),
                                                           0.15 * std::sin(2 * M_PI * 0.18 * tt + phase[1]),
                                                           0.12 * std::sin(2 * M_PI * 0.26 * tt + phase[2]));
    // Where it looks. fr1/xyz's operator moved the Kinect along its axes; he did not aim it at one point.
    // A gaze held on the desk (generator 6) turned the camera against its own translation, so the desk
    // moved a median 11.7 px per stride-5 pair in the image where on fr1/xyz's tune half it moves 26.0 px.
    // Now the aim point moves with the eye (`follow` = 1 would keep the view direction fixed) and
    // sways (`sway`, at 0.4 and 0.55 Hz): on tune seeds 1-4, follow 1.1 and sway 0.9 give 26.3 px and 2.35 deg
    // (fr1/xyz: 26.0 px, 2.40 deg); results/tuning/desk_path/tuning.md has the grids and their rules.
    const double follow = 1.1, sway = 0.9;
    const Eigen::Vector3d target = desk + follow * (eye - eye_mean) +
                                   Eigen::Vector3d(sway * 0.1 * std::sin(2 * M_PI * 0.42 * tt + phase[3]), 0.1,
                                                   sway * 0.06 * std::sin(2 * M_PI * 0.3 * tt + phase[4]));
    return look_along(eye, target - eye, 0.03 * std::sin(2 * M_PI * 0.17 * tt + phase[5]));
  }
  if (name == "scan") {  // fr1/desk's motion: a hand-held walk around the office desk, looking down at it
    // Speeds as TUM publishes them for fr1/desk (0.41 m/s, 23.3 deg/s; its ground truth in shared/datasets
    // gives 0.41 m/s and 24 deg/s over 1 s steps) and its viewing distance (median valid depth of its 9
    // frames: 1.12 m). fr1/desk is test data (experiments/splits.yaml): only these properties of the
    // recording were used, no method's result on it. This path (seed 2, 10 s, 0.5 s steps): 0.43 m/s,
    // 23.5 deg/s, median depth 1.26 m (the desk stands free in the room, so more of the far room shows
    // than behind fr1's desks). The orbit (0.38 rad/s at ~1 m) gives most of the speed, the swaying gaze
    // the rest of the turn; the eye is ~0.7 m above the desk top.
    const Eigen::Vector3d desk = desk_centre(room);
    const double azimuth = yaw0 + 0.38 * t + 0.3 * std::sin(2 * M_PI * 0.08 * t + phase[0]);
    const double radius = 1.0 + 0.12 * std::sin(2 * M_PI * 0.13 * t + phase[1]);
    const Eigen::Vector3d eye = desk + Eigen::Vector3d(radius * std::cos(azimuth), radius * std::sin(azimuth),
                                                       0.7 + 0.08 * std::sin(2 * M_PI * 0.21 * t + phase[2]));
    const Eigen::Vector3d target = desk + Eigen::Vector3d(0.35 * std::sin(2 * M_PI * 0.17 * t + phase[3]),
                                                          0.25 * std::sin(2 * M_PI * 0.11 * t + phase[4]), -0.05);
    return look_along(eye, target - eye, 0.06 * std::sin(2 * M_PI * 0.19 * t + phase[5]));
  }
  if (name == "robot") {
    const double a = 0.22 * room.width, b = 0.22 * room.length, speed = 0.3;  // m/s along the path
    const double omega = speed / (0.5 * (a + b));
    const double s = omega * t + phase[0];
    const Eigen::Vector3d eye = centre + Eigen::Vector3d(a * std::cos(s), b * std::sin(s), 0.5);
    const Eigen::Vector3d tangent(-a * std::sin(s), b * std::cos(s), 0);
    return look_along(eye, tangent);
  }
  const double yaw = yaw0 + 2 * M_PI * turn;  // rotate
  return look_along(centre + Eigen::Vector3d(0, 0, 1.2), {std::cos(yaw), std::sin(yaw), 0});
}

}  // namespace

std::vector<Pose> make_camera_path(const std::string& name, const SceneConfig& room, size_t frames, double fps,
                                   uint64_t seed) {
  if (!is_camera_path(name)) throw std::invalid_argument("unknown camera path '" + name + "'");
  std::vector<Pose> poses;
  for (size_t i = 0; i < frames; ++i)
    poses.push_back(pose_on_path(name, room, i / fps, double(i) / double(frames), seed));
  return poses;
}

Pose camera_pose_at(const std::string& name, const SceneConfig& room, double t, size_t frames, double fps,
                    uint64_t seed) {
  if (!is_camera_path(name)) throw std::invalid_argument("unknown camera path '" + name + "'");
  return pose_on_path(name, room, t, t * fps / double(frames), seed);
}

void require_path_inside_room(const std::string& name, const SceneConfig& room, size_t frames, double fps,
                              uint64_t seed) {
  const double margin = 0.1;
  const Eigen::Vector3d size(room.width, room.length, room.height);
  const auto poses = make_camera_path(name, room, frames, fps, seed);
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d eye = poses[i].translation();
    if ((eye.array() >= margin).all() && (eye.array() <= size.array() - margin).all()) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "camera path '%s' leaves the %.2f x %.2f x %.2f m room at frame %zu (camera at %.2f, %.2f, %.2f m): "
                  "use a larger room",
                  name.c_str(), room.width, room.length, room.height, i, eye.x(), eye.y(), eye.z());
    throw ConfigError(buf);
  }
}

}  // namespace rgbd::synth
