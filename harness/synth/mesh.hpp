#pragma once
// Triangle-mesh scenes for the ray-traced synthetic Kinect: any geometry a room offers
// (slopes, curved and rotated objects), each triangle with a material that says how it looks to the colour
// camera and how it returns the Kinect's infrared pattern.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace rgbd::synth {

/// How a surface looks. Colour comes from, in order: the texture (through the mesh's uvs when
/// `uv_mapped`, else planar world mapping: the hit point projected on the plane of its normal's dominant
/// axis, offset by u0, v0, repeated), the mesh's vertex colours, `colour`.
struct Material {
  cv::Mat texture;         ///< CV_8UC3 BGR, or empty
  bool uv_mapped = false;  ///< texture coordinates from TriangleMesh::uvs (a loaded model)
  double texel_m = 0.008;  ///< planar mapping: metres per texel
  double u0 = 0, v0 = 0;   ///< planar mapping: world coordinate of texel 0 along the two axes
  double turn = 0;         ///< planar mapping: texture axes turned by this angle (rad) about texel 0
  /// Planar mapping of an object's print: faces whose normal is mostly horizontal (the sides of a book, a
  /// carton, a keyboard) carry the texture upright, u to the right as seen from outside the face and v up,
  /// where the dominant-axis mapping would smear it on the sides the turn does not align and mirror it on
  /// half of them (SIFT and SURF are not mirror invariant). Faces mostly up or down keep the turned mapping.
  bool sides_upright = false;
  cv::Vec3f colour{170, 170, 170};  ///< BGR 0-255, without texture or vertex colours
  float shade = 1.f;                ///< fixed albedo factor (the box room's per-face shades)
  /// Low infrared albedo (black plastic, dark fabric, a monitor): the projector's speckle returns too weakly
  /// to correlate, so the Kinect reports no depth on most of it (Khoshelham & Oude Elberink 2012, sec. 4).
  bool ir_dark = false;
  /// Specular (glass, polished metal): the pattern mirrors away, depth is missing except where it
  /// scatters, and missing in the highlight where the pattern saturates the IR camera.
  bool specular = false;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> material;              ///< per triangle, into `materials`
  std::vector<cv::Vec3f> vertex_colours;  ///< BGR 0-255 per vertex, or empty
  std::vector<Eigen::Vector2f> uvs;       ///< texture coordinates per vertex (0-1, v up), or empty
  std::vector<Material> materials;

  size_t size() const { return triangles.size(); }
  int add_material(Material m) {
    materials.push_back(std::move(m));
    return int(materials.size()) - 1;
  }
};

/// Builders, each appending triangles of material `mat` (outward-facing, counter-clockwise seen from outside).
void add_quad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
              const Eigen::Vector3f& d, int mat);
/// A box of half extents `half`, centred at the origin of `pose` (world from box).
void add_box(TriangleMesh& m, const Eigen::Isometry3f& pose, const Eigen::Vector3f& half, int mat);
/// A closed cylinder along the z axis of `pose`, from z = 0 to `height`, `segments` around.
void add_cylinder(TriangleMesh& m, const Eigen::Isometry3f& pose, float radius, float height, int segments, int mat);
/// A UV sphere: `rings` x `segments` quads.
void add_sphere(TriangleMesh& m, const Eigen::Vector3f& centre, float radius, int rings, int segments, int mat);

/// Unit normal of triangle `tri` (counter-clockwise winding).
Eigen::Vector3f triangle_normal(const TriangleMesh& m, int tri);

/// Colour (BGR 0-255, before shading) of triangle `tri` at world point `p` with barycentric (b1, b2).
cv::Vec3f surface_colour(const TriangleMesh& m, int tri, const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                         float b1, float b2);

}  // namespace rgbd::synth
