#pragma once
// An indoor room for the synthetic generator: an axis-aligned box room (walls, floor, ceiling),
// furniture boxes against the walls and free-standing ones, and poster landmarks at known positions on the walls.
// World frame: x along the width, y along the length, z up; floor at z = 0.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace rgbd::synth {

/// An axis-aligned textured rectangle. Its plane is `axis` = `coord`; texture u, v run along the two
/// other axes (x-planes: y, z; y-planes: x, z; z-planes: x, y), starting at (u0, v0).
struct Face {
  int axis = 0;
  double coord = 0;
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  cv::Mat texture;  ///< CV_8UC3, one texel = texel_m
  double texel_m = 0.008;
  float shade = 1.f;  ///< fixed Lambertian factor of the face
};

/// The axes texture u and v of a Face on an `axis`-plane run along (see Face).
inline int u_axis(int axis) { return axis == 0 ? 1 : 0; }
inline int v_axis(int axis) { return axis == 2 ? 1 : 2; }

struct Box {
  Eigen::Vector3d min, max;
  int first_face = 0;  ///< its 6 faces in Scene::faces, order -x +x -y +y -z +z
};

struct Landmark {
  int id = 0;
  Eigen::Vector3d center;  ///< world, metres
  Eigen::Vector3d normal;  ///< into the room
  double size = 0.6;       ///< square poster side, metres
  cv::Mat image;           ///< the poster as printed (the landmark library's image)
  int face = -1;           ///< index into Scene::faces of the poster quad
};

struct SceneConfig {
  double width = 7.0, length = 10.0, height = 3.0;  ///< paper 002's rooms are 7 m and 10 m wide
  int boxes = 8;                                    ///< furniture against the walls
  int free_boxes = 4;  ///< free-standing furniture between the camera area and the corners: without it
                       ///< a view of one wall and the floor leaves geometric registration (ICP) a free
                       ///< direction along their intersection
  int landmarks = 6;
  double landmark_height = 1.6;  ///< poster centres above the floor (m); paper 001's landmarks stand low
  uint64_t seed = 1;
  double texel_m = 0.008;
};

struct Scene {
  SceneConfig config;
  Eigen::Vector3d room_min = Eigen::Vector3d::Zero(), room_max;
  std::vector<Face> faces;  ///< 0-5: room (-x +x -y +y floor ceiling), then posters, then box faces
  std::vector<Box> boxes;
  std::vector<Landmark> landmarks;
};

/// Parses "room-7x10" or "room-7x10x3" (width x length [x height], metres) into `config`.
bool parse_scene_name(const std::string& name, SceneConfig& config);

Scene build_scene(const SceneConfig& config);

/// Centre of the office desk's top in desk-* scenes (mesh_scene.hpp): 1.05 m in front (+y) of the room's
/// centre, 0.74 m high. The `desk` camera path films it.
Eigen::Vector3d desk_centre(const SceneConfig& room);

/// Euclidean distance from p to the nearest face of the scene (every face is a closed axis-aligned
/// rectangle, so this is exact: the distance to the plane combined with the overshoot of the rectangle's
/// u and v extents). The ground truth of mesh-to-surface distances (harness/runner/mesh_results.cpp).
double distance_to_surface(const Scene& scene, const Eigen::Vector3d& p);

}  // namespace rgbd::synth
