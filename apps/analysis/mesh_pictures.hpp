#pragma once
// Pictures that show where a method went wrong, one set per dataset of a results folder:
//   contact sheets: a row per method (the every-frame reference first), the same three views in every row,
//   fitted to the reference; shaded (uniform grey, lit) and as an error heatmap (each vertex's distance to
//   that row's reference, one colour scale for the sheet with a legend in cm);
//   a top-down slice: the points of each method's map and of its reference within a band at a declared
//   height, overlaid in two colours, so a doubled wall shows at a glance.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/blocks/meshing/mesh_render.hpp"
#include "harness/core/pose.hpp"

namespace rgbd {

struct ReviewViews {
  std::vector<std::string> names;  ///< "cameras", "oblique", "top"
  std::vector<blocks::RenderCamera> cameras;
};

/// From the true cameras' mean view: behind the cameras (what they saw), oblique from above their left, and
/// from above (the cameras' forward pointing up the image), each fitted to the reference's points.
ReviewViews review_views(const std::vector<Pose>& cameras, const std::vector<Eigen::Vector3d>& reference,
                         const Eigen::Vector3d& up, int width, int height);

/// The heatmap's colour of a distance: OpenCV's turbo over [0, max_m], saturated beyond (RGB in [0, 1]).
Eigen::Vector3d heat_colour(double distance_m, double max_m);

struct SheetRow {
  std::vector<std::string> label;      ///< lines of text left of the views
  std::vector<cv::Mat> shaded, error;  ///< one image per view
  std::string why;                     ///< why there are no images ("" when there are)
};

/// The row of one mesh: its views shaded and as a heatmap of vertex_error_m (one per vertex).
SheetRow render_row(const std::vector<std::string>& label, const blocks::SurfaceMesh& mesh,
                    const std::vector<float>& vertex_error_m, const ReviewViews& views, double heat_max_m);

/// The sheet: a title, the views' names, one row per mesh, and in heatmap form a legend of the colour scale.
cv::Mat contact_sheet(const std::string& title, const std::vector<SheetRow>& rows, const ReviewViews& views,
                      bool heatmap, double heat_max_m);

struct SlicePanel {
  std::string label;
  std::vector<Eigen::Vector3d> reference, map;  ///< points in the world frame
};

/// The slice overlay: one panel per method, the reference's points in blue and the map's in red, within
/// +- thickness / 2 of `height` along `up`, seen from above with `forward` (horizontal) up the image; every
/// panel at the same scale and extent (the first panel's reference, the every-frame one, with a margin).
cv::Mat slice_overlay(const std::string& title, const std::vector<SlicePanel>& panels, const Eigen::Vector3d& up,
                      const Eigen::Vector3d& forward, double height, double thickness);

/// The cameras' mean viewing direction projected on the plane normal to `up` (unit).
Eigen::Vector3d horizontal_forward(const std::vector<Pose>& cameras, const Eigen::Vector3d& up);

/// Writes a PNG (or, for a .jpg path, a JPEG of quality 90) atomically.
void write_picture(const std::string& path, const cv::Mat& image);

}  // namespace rgbd
