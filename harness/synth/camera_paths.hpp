#pragma once
// Camera trajectories through a synthetic room (poses T_world_cam, optical frame x right, y down, z fwd).
#include <cstdint>
#include <string>
#include <vector>

#include "harness/core/pose.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd::synth {

/// "handheld": a person walking slowly in the middle of the room, ~1.4 m high, turning ~20 deg/s with
///             small pitch and roll wobble;
/// "robot":    a robot-mounted camera 0.5 m above the floor driving an ellipse, level (planar motion,
///             heading along the path) as in paper 001;
/// "rotate":   a camera turning in place at the room centre, 1.2 m high, one full turn over the
///             sequence (paper 002's room measurement);
/// "desk":     fr1/xyz's motion: a camera ~1.2 m from the office desk of desk-* scenes, translating along
///             x, y and z (+-22, 15, 12 cm at 0.23-0.34 Hz) while it keeps the desk in view; as fast as
///             fr1/xyz's first 240 frames (the ones in shared/datasets), which move faster than TUM's means
///             for the whole recording (0.24 m/s, 8.9 deg/s): a stride-5 pair ~6 cm and ~2.7 deg;
/// "scan":     fr1/desk's motion: a hand-held walk around the office desk of desk-* scenes, ~1 m from its
///             centre and ~0.7 m above its top, looking down at it (~0.43 m/s and ~24 deg/s, as TUM
///             publishes for fr1/desk; median depth ~1.3 m against fr1/desk's 1.1 m). The embedded
///             default hand-held sequence (`generate`). Other scenes have no desk: it circles that spot.
bool is_camera_path(const std::string& name);

std::vector<Pose> make_camera_path(const std::string& name, const SceneConfig& room, size_t frames, double fps,
                                   uint64_t seed);

/// The pose of the same path at any time t (s; frame i of make_camera_path is t = i / fps), for
/// colour and depth exposed at their own stamps and for motion blur.
Pose camera_pose_at(const std::string& name, const SceneConfig& room, double t, size_t frames, double fps,
                    uint64_t seed);

/// ConfigError naming the first frame whose camera stands outside `room` or within 0.1 m of a wall, floor
/// or ceiling (the desk and scan paths are fixed in metres, so a small room puts the camera through a
/// wall: images of the outside of the room, not an error anyone would see in the numbers).
void require_path_inside_room(const std::string& name, const SceneConfig& room, size_t frames, double fps,
                              uint64_t seed);

/// Camera looking along `forward` (world), level with the floor apart from `roll` about forward.
Pose look_along(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward, double roll = 0.0);

}  // namespace rgbd::synth
