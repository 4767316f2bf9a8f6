#include "apps/analysis/mesh_pictures.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"

namespace rgbd {
namespace {

constexpr int kLabelWidth = 200, kTitle = 34, kHeader = 22, kLegend = 64;
const cv::Scalar kInk(40, 40, 40), kRule(210, 210, 210);

void text(cv::Mat& img, const std::string& s, int x, int y, double scale = 0.45, int thickness = 1) {
  cv::putText(img, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, thickness, cv::LINE_AA);
}

/// `s` cut to `width` pixels at the labels' font, with "..." where it was cut.
std::string fitted(std::string s, int width) {
  auto w = [](const std::string& t) { return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, nullptr).width; };
  if (w(s) <= width) return s;
  while (!s.empty() && w(s + "...") > width) s.pop_back();
  return s + "...";
}

const cv::Mat& turbo() {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1), out;
    for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = uchar(i);
    cv::applyColorMap(ramp, out, cv::COLORMAP_TURBO);
    return out;
  }();
  return lut;
}

/// 32 levels per channel (the white background kept white): PNG compresses the pictures far better, and a step
/// of the heatmap's colour is still under 2 mm of its 5 cm scale.
cv::Mat posterized(const cv::Mat& image) {
  static const cv::Mat table = [] {
    cv::Mat t(1, 256, CV_8UC1);
    for (int v = 0; v < 256; ++v) t.at<uchar>(0, v) = uchar(v == 255 ? 255 : (v / 8) * 8 + 4);
    return t;
  }();
  cv::Mat out;
  cv::LUT(image, table, out);
  return out;
}

cv::Vec3b heat_bgr(double t) { return turbo().at<cv::Vec3b>(0, std::clamp(int(std::lround(t * 255)), 0, 255)); }

/// The colour bar under a heatmap sheet: 0 to max in cm, a tick per cm (per 2 or 5 cm for wider scales).
void draw_legend(cv::Mat& img, int x, int y, int width, double max_m) {
  const int bar = 14;
  for (int i = 0; i < width; ++i)
    cv::line(img, {x + i, y}, {x + i, y + bar}, cv::Scalar(heat_bgr(double(i) / (width - 1))), 1);
  cv::rectangle(img, {x, y}, {x + width - 1, y + bar}, kInk, 1);
  const double max_cm = max_m * 100, step = max_cm <= 10 ? 1 : max_cm <= 20 ? 2 : 5;
  for (double cm = 0; cm <= max_cm + 1e-9; cm += step) {
    const int px = x + int(std::lround(cm / max_cm * (width - 1)));
    cv::line(img, {px, y + bar}, {px, y + bar + 5}, kInk, 1);
    text(img, format_fixed(cm, 0), px - 4, y + bar + 18);
  }
  text(img,
       "distance of each vertex to its row's reference [cm]; " + format_fixed(max_cm, 0) +
           " cm and beyond in the top colour",
       x, y + bar + 38);
}

}  // namespace

Eigen::Vector3d horizontal_forward(const std::vector<Pose>& cameras, const Eigen::Vector3d& up) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& c : cameras) f += c.rotation().col(2);
  f -= f.dot(up) * up;
  if (f.norm() < 1e-9) f = up.unitOrthogonal();
  return f.normalized();
}

ReviewViews review_views(const std::vector<Pose>& cameras, const std::vector<Eigen::Vector3d>& reference,
                         const Eigen::Vector3d& up, int width, int height) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& c : cameras) mean += c.rotation().col(2);
  const Eigen::Vector3d forward = horizontal_forward(cameras, up), right = forward.cross(up);
  const Eigen::Vector3d look = mean.norm() > 1e-9 ? mean.normalized() : forward;
  ReviewViews v;
  v.names = {"from behind the cameras", "oblique, from above left", "from above"};
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> fronts = {
      {-look, up}, {(-forward - 0.7 * right + 1.1 * up).normalized(), up}, {up, forward}};
  for (const auto& [front, image_up] : fronts) {
    // What lies between the eye and the nearest true camera (a wall behind the cameras, the ceiling above
    // them) would hide what they saw: it is clipped, and the view is fitted to what remains.
    const Eigen::Vector3d along = -front;
    double clip = INFINITY;
    for (const auto& c : cameras) clip = std::min(clip, c.translation().dot(along));
    std::vector<Eigen::Vector3d> kept;
    for (const auto& p : reference)
      if (p.dot(along) >= clip) kept.push_back(p);
    blocks::RenderCamera camera = blocks::fit_camera(kept.empty() ? reference : kept, front, image_up, width, height);
    camera.z_near = std::max(0.0, clip - camera.eye.dot(along));
    v.cameras.push_back(camera);
  }
  return v;
}

Eigen::Vector3d heat_colour(double distance_m, double max_m) {
  const cv::Vec3b c = heat_bgr(std::isfinite(distance_m) ? distance_m / max_m : 1.0);
  return {c[2] / 255.0, c[1] / 255.0, c[0] / 255.0};
}

SheetRow render_row(const std::vector<std::string>& label, const blocks::SurfaceMesh& mesh,
                    const std::vector<float>& vertex_error_m, const ReviewViews& views, double heat_max_m) {
  SheetRow row;
  row.label = label;
  if (mesh.faces.empty()) return row.why = "empty mesh", row;
  blocks::RenderStyle style;
  // Normals averaged over 32 neighbours (a few centimetres on a 2 cm map): the shape reads, not the sensor's
  // noise, which the heatmap and the tables show.
  style.normals = blocks::smoothed_vertex_normals(mesh, 32);
  style.lit = false;  // shaded here: one light per view, from the eye and a little above
  for (const auto& camera : views.cameras) {
    const Eigen::Vector3d light =
        ((camera.eye - camera.lookat).normalized() + 0.5 * camera.up.normalized()).normalized();
    std::vector<Eigen::Vector3d> grey, heat;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const double lambert = std::abs(style.normals[i].dot(light));
      grey.push_back(Eigen::Vector3d::Constant(0.18 + 0.77 * lambert));
      heat.push_back(heat_colour(i < vertex_error_m.size() ? vertex_error_m[i] : NAN, heat_max_m) *
                     (0.65 + 0.35 * lambert));
    }
    auto images = blocks::render_mesh(mesh, {grey, heat}, {camera}, row.why, style);
    if (images.size() != 2) {
      if (row.why.empty()) row.why = "not rendered";
      row.shaded.clear(), row.error.clear();
      return row;
    }
    row.shaded.push_back(posterized(images[0][0]));
    row.error.push_back(posterized(images[1][0]));
  }
  return row;
}

cv::Mat contact_sheet(const std::string& title, const std::vector<SheetRow>& rows, const ReviewViews& views,
                      bool heatmap, double heat_max_m) {
  const int pw = views.cameras.at(0).width, ph = views.cameras.at(0).height, n = int(views.cameras.size());
  const int width = kLabelWidth + n * pw, height = kTitle + kHeader + int(rows.size()) * ph + (heatmap ? kLegend : 0);
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar::all(255));
  text(sheet, title, 8, 23, 0.6, 1);
  for (int v = 0; v < n; ++v) text(sheet, views.names.at(size_t(v)), kLabelWidth + v * pw + 6, kTitle + 15);
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y = kTitle + kHeader + int(r) * ph;
    cv::line(sheet, {0, y}, {width - 1, y}, kRule, 1);
    for (size_t l = 0; l < rows[r].label.size(); ++l)
      text(sheet, fitted(rows[r].label[l], kLabelWidth - 12), 8, y + 22 + 18 * int(l));
    const auto& images = heatmap ? rows[r].error : rows[r].shaded;
    if (images.empty()) text(sheet, "no picture: " + rows[r].why, kLabelWidth + 8, y + ph / 2);
    for (size_t v = 0; v < images.size() && int(v) < n; ++v)
      images[v].copyTo(sheet(cv::Rect(kLabelWidth + int(v) * pw, y, pw, ph)));
  }
  if (heatmap) draw_legend(sheet, kLabelWidth, height - kLegend + 6, n * pw - 24, heat_max_m);
  return sheet;
}

cv::Mat slice_overlay(const std::string& title, const std::vector<SlicePanel>& panels, const Eigen::Vector3d& up,
                      const Eigen::Vector3d& forward, double height, double thickness) {
  const Eigen::Vector3d e2 = forward, e1 = forward.cross(up);  // image up, image right
  auto in_band = [&](const Eigen::Vector3d& p) { return std::abs(p.dot(up) - height) <= thickness / 2; };
  Eigen::AlignedBox2d box;
  for (const auto& p : panels.at(0).reference)
    if (in_band(p)) box.extend(Eigen::Vector2d(p.dot(e1), p.dot(e2)));
  if (box.isEmpty()) box.extend(Eigen::Vector2d(-1, -1)), box.extend(Eigen::Vector2d(1, 1));
  box.min() -= Eigen::Vector2d::Constant(0.25), box.max() += Eigen::Vector2d::Constant(0.25);
  const double scale = 300.0 / box.sizes().maxCoeff();  // px per m
  const int w = int(std::ceil(box.sizes().x() * scale)), h = int(std::ceil(box.sizes().y() * scale)) + 20;
  const int cols = std::min<int>(4, int(panels.size())), rows = (int(panels.size()) + cols - 1) / cols;
  cv::Mat out(kTitle + 40 + rows * (h + 8), cols * (w + 8), CV_8UC3, cv::Scalar::all(255));
  text(out, title, 8, 23, 0.6);
  text(out,
       "blue: the reference (true poses); red: the method's map; slice " + format_fixed(height, 2) + " +- " +
           format_fixed(thickness / 2, 2) + " m, seen from above; bar: 1 m",
       8, kTitle + 22);
  auto draw = [&](cv::Mat& panel, const std::vector<Eigen::Vector3d>& points, const cv::Scalar& colour) {
    for (const auto& p : points) {
      if (!in_band(p)) continue;
      const int x = int((p.dot(e1) - box.min().x()) * scale), y = 20 + int((box.max().y() - p.dot(e2)) * scale);
      if (x >= 0 && x + 1 < w && y >= 20 && y + 1 < h) cv::rectangle(panel, {x, y}, {x + 1, y + 1}, colour, cv::FILLED);
    }
  };
  for (size_t i = 0; i < panels.size(); ++i) {
    cv::Mat panel = out(cv::Rect(int(i) % cols * (w + 8) + 4, kTitle + 40 + int(i) / cols * (h + 8), w, h));
    cv::rectangle(panel, {0, 19}, {w - 1, h - 1}, kRule, 1);
    text(panel, panels[i].label, 4, 14);
    draw(panel, panels[i].reference, cv::Scalar(200, 120, 20));
    draw(panel, panels[i].map, cv::Scalar(30, 30, 220));
    cv::line(panel, {8, h - 10}, {8 + int(scale), h - 10}, kInk, 2);
  }
  return out;
}

void write_picture(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  const bool jpeg = path.size() > 4 && path.substr(path.size() - 4) == ".jpg";
  cv::imencode(
      jpeg ? ".jpg" : ".png", image, bytes,
      jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, 90} : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 9});
  write_file_atomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace rgbd
