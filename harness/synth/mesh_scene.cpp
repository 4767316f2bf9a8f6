#include "harness/synth/mesh_scene.hpp"

#include <cmath>

#include "harness/core/error.hpp"
#include "harness/synth/texture.hpp"

namespace rgbd::synth {
namespace {

using Eigen::Vector3f;

Eigen::Isometry3f placed(float x, float y, float z, float yaw, float pitch = 0.f) {
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.translate(Vector3f(x, y, z));
  T.rotate(Eigen::AngleAxisf(yaw, Vector3f::UnitZ()));
  T.rotate(Eigen::AngleAxisf(pitch, Vector3f::UnitX()));
  return T;
}

/// Materials of the clutter: a texture of one of five frequencies, so the scene offers feature detectors
/// what a real room does (much plain paint and fabric, some busy print, some wood).
class MaterialMaker {
 public:
  MaterialMaker(TriangleMesh& mesh, uint64_t seed) : mesh_(mesh), rng_(seed) {}

  int random(double size_m) {
    const int kind = rng_.uniform(0, 5);
    const double texel = 0.004;
    const int px = std::max(64, std::min(1024, int(size_m / texel)));
    const cv::Scalar base(rng_.uniform(40, 220), rng_.uniform(40, 220), rng_.uniform(40, 220));
    Material m;
    m.texel_m = texel;
    switch (kind) {
      case 0:
        m.texture = make_plain_texture(px, px, texel, base, 6.0, next());
        break;
      case 1:
        m.texture = make_surface_texture(px, px, texel, next(), 15.0, 0.05, 0.3);
        break;  // sparse, large
      case 2:
        m.texture = make_surface_texture(px, px, texel, next(), 120.0);
        break;  // busy print
      case 3:
        m.texture = make_surface_texture(px, px, texel, next(), 900.0, 0.01, 0.05);
        break;  // fine
      default:
        m.texture = make_grain_texture(px, px, texel, base, next());  // wood
    }
    return mesh_.add_material(std::move(m));
  }
  int plain(const cv::Scalar& base, double amplitude, double size_m) {
    Material m;
    m.texel_m = 0.008;
    const int px = std::max(64, std::min(1024, int(size_m / m.texel_m)));
    m.texture = make_plain_texture(px, px, m.texel_m, base, amplitude, next());
    return mesh_.add_material(std::move(m));
  }
  int special(const cv::Scalar& base, bool ir_dark, bool specular) {
    const int id = plain(base, 3.0, 1.0);
    mesh_.materials[id].ir_dark = ir_dark;
    mesh_.materials[id].specular = specular;
    return id;
  }
  uint64_t next() { return uint64_t(rng_.next()) * 7919ULL + 13; }
  cv::RNG& rng() { return rng_; }

 private:
  TriangleMesh& mesh_;
  cv::RNG rng_;
};

void add_table(TriangleMesh& m, MaterialMaker& mk, const Eigen::Isometry3f& T, float w, float d, float h,
               int top = -1) {
  if (top < 0) top = mk.random(w);
  const int legs = mk.random(0.5);
  add_box(m, T * Eigen::Translation3f(0, 0, h - 0.02f), Vector3f(w / 2, d / 2, 0.02f), top);
  for (int k = 0; k < 4; ++k) {
    const float sx = (k % 2 ? 1.f : -1.f) * (w / 2 - 0.05f), sy = (k / 2 ? 1.f : -1.f) * (d / 2 - 0.05f);
    add_cylinder(m, T * Eigen::Translation3f(sx, sy, 0), 0.025f, h - 0.04f, 24, legs);
  }
}

void add_chair(TriangleMesh& m, MaterialMaker& mk, const Eigen::Isometry3f& T) {
  const int seat = mk.random(0.5), legs = mk.random(0.5);
  add_box(m, T * Eigen::Translation3f(0, 0, 0.45f), Vector3f(0.22f, 0.22f, 0.02f), seat);
  add_box(m, T * Eigen::Translation3f(0, 0.21f, 0.7f), Vector3f(0.22f, 0.015f, 0.22f), seat);
  for (int k = 0; k < 4; ++k)
    add_cylinder(m, T * Eigen::Translation3f((k % 2 ? 0.19f : -0.19f), (k / 2 ? 0.19f : -0.19f), 0), 0.018f, 0.43f, 16,
                 legs);
}

void add_shelf(TriangleMesh& m, MaterialMaker& mk, const Eigen::Isometry3f& T, float w, float h) {
  const int wood = mk.random(h);
  const float d = 0.3f;
  add_box(m, T * Eigen::Translation3f(-w / 2, 0, h / 2), Vector3f(0.015f, d / 2, h / 2), wood);
  add_box(m, T * Eigen::Translation3f(w / 2, 0, h / 2), Vector3f(0.015f, d / 2, h / 2), wood);
  const int boards = 4;
  for (int b = 0; b < boards; ++b) {
    const float z = 0.05f + b * (h - 0.1f) / (boards - 1);
    add_box(m, T * Eigen::Translation3f(0, 0, z), Vector3f(w / 2, d / 2, 0.012f), wood);
    if (b == boards - 1) break;
    // Objects on the board: books of varied size, some leaning, and now and then a ball or a jar.
    float x = -w / 2 + 0.04f;
    while (x < w / 2 - 0.08f) {
      const float bw = float(mk.rng().uniform(0.02, 0.07)), bh = float(mk.rng().uniform(0.15, 0.3));
      const int kind = mk.rng().uniform(0, 8);
      if (kind == 0) {
        add_sphere(m, T * Vector3f(x + 0.06f, 0, z + 0.07f), 0.06f, 24, 48, mk.random(0.4));
        x += 0.14f;
      } else if (kind == 1) {
        add_cylinder(m, T * Eigen::Translation3f(x + 0.05f, 0, z + 0.012f), 0.045f, 0.14f, 32, mk.random(0.3));
        x += 0.12f;
      } else {
        const float tilt = kind == 2 ? 0.25f : 0.f;
        add_box(
            m,
            T * Eigen::Translation3f(x + bw / 2, 0, z + 0.012f + bh / 2) * Eigen::AngleAxisf(tilt, Vector3f::UnitY()),
            Vector3f(bw / 2, 0.1f, bh / 2), mk.random(0.3));
        x += bw + 0.005f + (tilt > 0 ? 0.06f : 0.f);
      }
    }
  }
}

void add_sofa(TriangleMesh& m, MaterialMaker& mk, const Eigen::Isometry3f& T) {
  const int fabric = mk.plain(cv::Scalar(70, 60, 90), 5.0, 2.0);
  add_box(m, T * Eigen::Translation3f(0, 0, 0.2f), Vector3f(0.9f, 0.4f, 0.2f), fabric);
  add_box(m, T * Eigen::Translation3f(0, 0.3f, 0.6f), Vector3f(0.9f, 0.1f, 0.22f), fabric);
  for (float s : {-1.f, 1.f})
    add_box(m, T * Eigen::Translation3f(s * 0.8f, 0, 0.5f), Vector3f(0.1f, 0.4f, 0.12f), fabric);
  add_sphere(m, T * Vector3f(-0.45f, 0.1f, 0.52f), 0.13f, 32, 64, mk.random(0.5));  // a cushion
}

/// A material showing `texture` once across the horizontal rectangle centred at (x, y) and turned by `yaw`
/// (planar mapping in world x, y: texel 0 at its corner, the texture's axes turned with it), so a sheet,
/// cover or keyboard placed with that yaw reads as it was printed; its sides carry the print upright.
int printed(TriangleMesh& m, cv::Mat texture, double texel_m, float x, float y, float yaw = 0.f) {
  Material mat;
  mat.texel_m = texel_m;
  const double hu = 0.5 * texture.cols * texel_m, hv = 0.5 * texture.rows * texel_m, c = std::cos(yaw),
               s = std::sin(yaw);
  mat.u0 = x - (c * hu - s * hv), mat.v0 = y - (s * hu + c * hv);
  mat.turn = yaw;
  mat.sides_upright = true;  // a book's spine, a carton's sides: upright, not smeared or mirrored
  cv::flip(texture, mat.texture,
           0);  // texel rows run along +y, away from the desk's front: print reads upright from there
  return m.add_material(std::move(mat));
}

/// An office desk like the one fr1/xyz films (TUM: "a typical office desk"): a white top, a dark, shiny
/// monitor, a keyboard, books, mugs, printed papers, a phone and a small globe, at `c` (desk-top centre on
/// the floor plan), its front (the side the camera sees) towards -y. Papers, covers and keys carry text and
/// a regular key grid (texture.hpp): on fr1/xyz 43% of SIFT keypoints are at the finest scale (size < 3 px),
/// mostly on print, against 9% on the desk of random shapes alone.
void add_desk_clutter(TriangleMesh& m, MaterialMaker& mk, const Eigen::Vector3f& c, float h) {
  // What else a real desk holds (fr1/xyz's: cables, a pen holder, loose papers, a carton, a mouse), so that
  // clutter, not bare desk top, fills most of the view.
  cv::RNG& rng = mk.rng();
  for (int k = 0; k < 4; ++k) {  // loose printed sheets, at any turn
    const float px = c.x() + float(rng.uniform(-0.7, 0.7)), py = c.y() + float(rng.uniform(-0.3, 0.3));
    const float yaw = float(rng.uniform(-0.5, 0.5));
    add_box(m, placed(px, py, h + 0.001f + 0.0015f * k, yaw), Vector3f(0.105f, 0.148f, 0.001f),
            printed(m,
                    make_print_texture(420, 592, 0.0005, cv::Scalar(236, 238, 238), cv::Scalar(45, 40, 40), 0.0025,
                                       mk.next()),
                    0.0005, px, py, yaw));
  }
  for (int k = 0; k < 4; ++k) {  // cables: a random walk of thin segments over the desk top
    const int colour = mk.plain(k % 2 ? cv::Scalar(30, 30, 30) : cv::Scalar(210, 210, 205), 2.0, 0.3);
    Eigen::Vector3f p(c.x() + float(rng.uniform(-0.7, 0.7)), c.y() + float(rng.uniform(-0.3, 0.3)), h + 0.004f);
    float heading = float(rng.uniform(0.0, 2 * M_PI));
    for (int s = 0; s < 14; ++s) {
      heading += float(rng.uniform(-0.6, 0.6));
      Eigen::Vector3f dir(std::cos(heading), std::sin(heading), 0.f);
      // A segment that would leave the desk top turns back from that edge, so no cable floats past it.
      const Eigen::Vector3f end = p + 0.045f * dir;
      if (std::abs(end.x() - c.x()) > 0.78f) dir.x() = -dir.x();
      if (std::abs(end.y() - c.y()) > 0.38f) dir.y() = -dir.y();
      heading = std::atan2(dir.y(), dir.x());
      Eigen::Isometry3f P = Eigen::Isometry3f::Identity();
      P.translate(p);
      P.rotate(Eigen::Quaternionf::FromTwoVectors(Vector3f::UnitZ(), dir));
      add_cylinder(m, P, 0.003f, 0.045f, 8, colour);
      p += 0.045f * dir;
    }
  }
  {  // a pen holder with pens leaning in it
    const float x = c.x() + 0.45f, y = c.y() + 0.05f;
    add_cylinder(m, placed(x, y, h, 0), 0.04f, 0.1f, 32, mk.random(0.3));
    for (int k = 0; k < 6; ++k) {
      const float a = float(k) * 1.05f;
      add_cylinder(
          m, placed(x + 0.015f * std::cos(a), y + 0.015f * std::sin(a), h + 0.01f, a, float(rng.uniform(0.1, 0.35))),
          0.004f, 0.15f, 8,
          mk.plain(cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)), 2.0, 0.2));
    }
  }
  {  // a printed carton and a mouse
    const float x = c.x() - 0.05f, y = c.y() + 0.1f;
    add_box(m, placed(x, y, h + 0.09f, 0.3f), Vector3f(0.035f, 0.035f, 0.09f),
            printed(m, make_cover_texture(160, 160, 0.0005, mk.next()), 0.0005, x, y, 0.3f));
    add_box(m, placed(c.x() + 0.5f, c.y() - 0.2f, h + 0.015f, 0.2f), Vector3f(0.03f, 0.05f, 0.015f), mk.random(0.1));
  }
}

void add_office_desk(TriangleMesh& m, MaterialMaker& mk, const Eigen::Vector3f& c) {
  const Eigen::Isometry3f T = placed(c.x(), c.y(), 0, 0);
  const float h = 0.74f;
  add_table(m, mk, T, 1.6f, 0.8f, h, mk.plain(cv::Scalar(218, 222, 224), 4.0, 1.6));
  const int screen = mk.special(cv::Scalar(20, 20, 22), true, true);
  add_cylinder(m, T * Eigen::Translation3f(0.15f, 0.25f, h), 0.1f, 0.02f, 48, mk.random(0.3));
  add_box(m, T * Eigen::Translation3f(0.15f, 0.27f, h + 0.12f), Vector3f(0.03f, 0.02f, 0.1f), screen);
  add_box(m, T * Eigen::Translation3f(0.15f, 0.25f, h + 0.38f), Vector3f(0.3f, 0.025f, 0.2f), screen);
  const float kx = c.x() + 0.2f, ky = c.y() - 0.12f;
  add_box(m, placed(kx, ky, h + 0.015f, 0), Vector3f(0.23f, 0.08f, 0.015f),
          printed(m, make_keyboard_texture(460, 160, 0.001, mk.next()), 0.001, kx, ky));
  for (int k = 0; k < 4; ++k) {  // a stack of books, each turned a little
    const float bx = c.x() - 0.5f, by = c.y() - 0.05f;
    const float yaw = 0.2f * float(k) - 0.3f;
    add_box(m, placed(bx, by, h + 0.02f + 0.04f * k, yaw), Vector3f(0.12f, 0.09f, 0.02f),
            printed(m, make_cover_texture(480, 360, 0.0005, mk.next()), 0.0005, bx, by, yaw));
  }
  for (int k = 0; k < 3; ++k) {  // printed papers (A5), nearly square to the desk
    const float px = c.x() - 0.2f + 0.12f * k, py = c.y() - 0.2f;
    const float yaw = 0.06f * float(k) - 0.06f;
    add_box(m, placed(px, py, h + 0.002f + 0.003f * k, yaw), Vector3f(0.105f, 0.148f, 0.002f),
            printed(m,
                    make_print_texture(420, 592, 0.0005, cv::Scalar(238, 240, 240), cv::Scalar(40, 40, 45), 0.003,
                                       mk.next()),
                    0.0005, px, py, yaw));
  }
  add_cylinder(m, T * Eigen::Translation3f(-0.3f, 0.15f, h), 0.04f, 0.1f, 48, mk.random(0.3));
  add_cylinder(m, T * Eigen::Translation3f(-0.15f, 0.2f, h), 0.035f, 0.12f, 48, mk.random(0.3));
  add_box(m, T * Eigen::Translation3f(0.55f, -0.15f, h + 0.01f) * Eigen::AngleAxisf(-0.5f, Vector3f::UnitZ()),
          Vector3f(0.04f, 0.08f, 0.01f), mk.special(cv::Scalar(30, 30, 30), true, false));
  add_sphere(m, T * Vector3f(0.62f, 0.2f, h + 0.12f), 0.1f, 64, 128, mk.random(0.7));
  add_chair(m, mk, T * Eigen::Translation3f(0.1f, -0.75f, 0));
  add_desk_clutter(m, mk, c, h);
}

}  // namespace

bool is_mesh_scene_name(const std::string& name) {
  SceneConfig c;
  if (name.rfind("mesh:", 0) == 0) return name.size() > 5;
  if (name.rfind("clutter-", 0) == 0) return parse_scene_name("room-" + name.substr(8), c);
  if (name.rfind("desk-", 0) == 0) return parse_scene_name("room-" + name.substr(5), c);
  return parse_scene_name(name, c);
}

MeshScene box_room_mesh(const Scene& s) {
  MeshScene out;
  out.room = s.config;
  out.landmarks = s.landmarks;
  for (const Face& f : s.faces) {
    Material mat;
    mat.texture = f.texture;
    mat.texel_m = f.texel_m;
    mat.u0 = f.u0, mat.v0 = f.v0;
    mat.shade = f.shade;
    const int id = out.mesh.add_material(std::move(mat));
    const int ua = f.axis == 0 ? 1 : 0, va = f.axis == 2 ? 1 : 2;
    auto corner = [&](double u, double v) {
      Vector3f p;
      p[f.axis] = float(f.coord), p[ua] = float(u), p[va] = float(v);
      return p;
    };
    add_quad(out.mesh, corner(f.u0, f.v0), corner(f.u1, f.v0), corner(f.u1, f.v1), corner(f.u0, f.v1), id);
  }
  return out;
}

namespace {

/// A mesh file as the scene: moved so that its bounding box starts at the origin, which is the room the
/// camera paths move in.
MeshScene loaded_mesh_scene(const std::string& file, const SceneConfig& config) {
  MeshScene out;
  out.mesh = load_mesh_file(file);
  Vector3f lo = Vector3f::Constant(1e30f), hi = Vector3f::Constant(-1e30f);
  for (const auto& v : out.mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  for (auto& v : out.mesh.vertices) v -= lo;
  out.room = config;
  out.room.width = hi.x() - lo.x(), out.room.length = hi.y() - lo.y(), out.room.height = hi.z() - lo.z();
  return out;
}

/// The clutter scenes' objects, each placed by `at_wall` (a wall, a fraction along it, an inset and a turn)
/// at a depth `in_band` draws; every draw comes from `rng` in this order, so a seed gives one room.
template <class AtWall, class InBand>
void add_clutter_objects(TriangleMesh& m, MaterialMaker& mk, cv::RNG& rng, float H, const AtWall& at_wall,
                         const InBand& in_band) {
  for (int k = 0; k < 2; ++k) {  // tables, with things on them
    const Eigen::Isometry3f T = at_wall(rng.uniform(0, 4), float(rng.uniform(0.1, 0.9)), in_band(0.45f), 0.6f);
    add_table(m, mk, T, 1.2f, 0.7f, 0.74f);
    add_sphere(m, T * Vector3f(0.3f, 0.05f, 0.74f + 0.1f), 0.1f, 64, 128, mk.random(0.6));
    add_cylinder(m, T * Eigen::Translation3f(-0.35f, -0.1f, 0.74f), 0.04f, 0.1f, 48, mk.random(0.3));
    add_box(
        m,
        T * Eigen::Translation3f(0, 0.1f, 0.76f) * Eigen::AngleAxisf(float(rng.uniform(0.0, M_PI)), Vector3f::UnitZ()),
        Vector3f(0.15f, 0.11f, 0.02f), mk.random(0.4));
    add_chair(m, mk,
              T * Eigen::Translation3f(0, -0.55f, 0) *
                  Eigen::AngleAxisf(float(M_PI + rng.uniform(-0.5, 0.5)), Vector3f::UnitZ()));
  }
  for (int k = 0; k < 2; ++k)  // shelves against the walls
    add_shelf(m, mk, at_wall(k == 0 ? 0 : 1, float(rng.uniform(0.15, 0.85)), 0.18f, 0.05f), 0.9f, 1.8f);
  add_sofa(m, mk, at_wall(rng.uniform(2, 4), float(rng.uniform(0.2, 0.8)), 0.45f, 0.3f));
  for (int k = 0; k < 2; ++k) {  // free chairs at any turn
    add_chair(m, mk, at_wall(rng.uniform(0, 4), float(rng.uniform(0.05, 0.95)), in_band(0.3f), float(M_PI)));
  }
  for (int k = 0; k < 3; ++k) {  // bins
    const Eigen::Isometry3f T = at_wall(rng.uniform(0, 4), float(rng.uniform(0.0, 1.0)), in_band(0.2f), 0.f);
    add_cylinder(m, T, 0.15f, float(rng.uniform(0.3, 0.6)), 64,
                 k == 0 ? mk.special(cv::Scalar(25, 25, 25), true, false) : mk.random(1.0));
  }
  {  // a large ball and a floor lamp
    const Eigen::Isometry3f B = at_wall(rng.uniform(0, 4), float(rng.uniform(0.1, 0.9)), in_band(0.35f), 0.f);
    add_sphere(m, B * Vector3f(0, 0, 0.3f), 0.3f, 96, 192, mk.random(2.0));
    const Eigen::Isometry3f P = at_wall(rng.uniform(0, 4), float(rng.uniform(0.0, 1.0)), 0.3f, 0.f);
    add_cylinder(m, P, 0.15f, 0.03f, 48, mk.random(1.0));
    add_cylinder(m, P, 0.015f, 1.5f, 24, mk.random(0.5));
    add_sphere(m, P * Vector3f(0, 0, 1.6f), 0.16f, 64, 128, mk.plain(cv::Scalar(220, 235, 240), 2.0, 1.0));
  }
  {  // a board leaning on a wall (a sloped surface) and a TV on a low cabinet (dark, shiny screen)
    const Eigen::Isometry3f T = at_wall(rng.uniform(0, 4), float(rng.uniform(0.1, 0.9)), 0.35f, 0.f);
    add_box(m, T * Eigen::Translation3f(0, 0, 0.6f) * Eigen::AngleAxisf(-0.5f, Vector3f::UnitX()),
            Vector3f(0.4f, 0.01f, 0.65f), mk.random(1.3));
    const Eigen::Isometry3f C = at_wall(rng.uniform(0, 4), float(rng.uniform(0.1, 0.9)), 0.25f, 0.15f);
    add_box(m, C * Eigen::Translation3f(0, 0, 0.25f), Vector3f(0.6f, 0.2f, 0.25f), mk.random(1.2));
    add_box(m, C * Eigen::Translation3f(0, 0.05f, 0.85f), Vector3f(0.5f, 0.02f, 0.3f),
            mk.special(cv::Scalar(15, 15, 15), true, true));
  }
  {  // a pillar from floor to ceiling in one corner zone
    const Eigen::Isometry3f T = at_wall(rng.uniform(0, 4), rng.uniform(0, 2) ? 0.02f : 0.98f, 0.45f, 0.f);
    add_cylinder(m, T, 0.2f, H, 96, mk.random(H));
  }
}

}  // namespace

MeshScene build_mesh_scene(const std::string& name, const SceneConfig& config) {
  if (name.rfind("mesh:", 0) == 0) return loaded_mesh_scene(name.substr(5), config);
  const bool desk = name.rfind("desk-", 0) == 0, clutter = desk || name.rfind("clutter-", 0) == 0;
  SceneConfig c = config;
  if (!parse_scene_name(clutter ? "room-" + name.substr(desk ? 5 : 8) : name, c))
    throw ConfigError("synthetic scene '" + name +
                      "': expected room-WxL[xH], clutter-WxL[xH], desk-WxL[xH] or mesh:FILE");
  if (!clutter) return box_room_mesh(build_scene(c));

  // Clutter: the room's walls, posters and (fewer) furniture boxes, then the objects below, each near a wall
  // (within `band` of it, clear of the centre where the hand-held and robot paths run), at a random turn.
  c.boxes = std::min(c.boxes, 4);
  MeshScene out = box_room_mesh(build_scene(c));
  TriangleMesh& m = out.mesh;
  // Paint: two of the four walls and the ceiling are made nearly plain, as in most real rooms.
  for (int face : {0, 3, 5}) {
    Material& wall = m.materials[face];
    wall.texture = make_plain_texture(wall.texture.cols, wall.texture.rows, wall.texel_m, cv::Scalar(200, 205, 210),
                                      8.0, c.seed * 31 + uint64_t(face));
  }
  MaterialMaker mk(m, c.seed * 0x9E3779B97F4A7C15ULL + 5);
  cv::RNG& rng = mk.rng();
  const float W = float(c.width), L = float(c.length), H = float(c.height);
  const float band = std::min(1.2f, 0.25f * float(std::min(c.width, c.length)));
  // A place `inset` from wall `wall` (0: x = 0, 1: x = W, 2: y = 0, 3: y = L) at fraction `s` along it,
  // facing into the room (the object's +y axis towards the wall) turned by up to `turn` radians.
  auto at_wall = [&](int wall, float s, float inset, float turn) {
    const float jitter = float(rng.uniform(-turn, turn));
    switch (wall) {
      case 0:
        return placed(inset, 0.5f + s * (L - 1.f), 0, float(M_PI / 2) + jitter);
      case 1:
        return placed(W - inset, 0.5f + s * (L - 1.f), 0, float(-M_PI / 2) + jitter);
      case 2:
        return placed(0.5f + s * (W - 1.f), inset, 0, float(M_PI) + jitter);
      default:
        return placed(0.5f + s * (W - 1.f), L - inset, 0, jitter);
    }
  };
  auto in_band = [&](float margin) {
    return float(rng.uniform(double(margin), double(std::max(margin, band - margin))));
  };

  add_clutter_objects(m, mk, rng, H, at_wall, in_band);
  if (desk) {  // an office's carpet: nearly plain, as on fr1's recordings
    Material& floor = m.materials[4];
    floor.texture = make_plain_texture(floor.texture.cols, floor.texture.rows, floor.texel_m, cv::Scalar(95, 100, 105),
                                       10.0, c.seed * 31 + 4);
    add_office_desk(m, mk, desk_centre(c).cast<float>());
  }
  return out;
}

}  // namespace rgbd::synth
