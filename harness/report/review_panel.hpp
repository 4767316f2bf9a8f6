#pragma once
// The review page's 3D panel, from what find_review_items found (review_index.hpp): every mesh read,
// placed in its dataset's display frame, decimated and written as a display copy (display_mesh.hpp) in
// <results>/review/, and a manifest for the page's script: per dataset its views (the reference first,
// then each method), per view one entry per algorithm (the copy, the full PLY's path and size, or why it is
// not shown), the trajectories, the heatmap's range, the framing box and the named cameras. Everything the
// page draws is computed here; the script only decodes and draws.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rgbd {

struct ReviewOptions {
  std::string data_root;  ///< where the datasets' ground truth is (fallback folders only)
  /// Display copy budgets: more faces than a view has pixels, and few enough that 8 meshes and a reference
  /// of one dataset stay well within issue 54's 30 MB and load quickly (measured: docs/review-page.md).
  size_t face_budget = 150000;
  size_t point_budget = 150000;
};

struct ReviewPanel {
  nlohmann::json manifest;            ///< {"datasets": [...]}; empty datasets: nothing to review
  std::vector<std::string> problems;  ///< each file missing or unreadable (also said in the manifest)
  size_t copies = 0, bytes = 0;       ///< display copies written and their size
};

/// Writes <results_dir>/review/*.js (stale copies removed) and returns the manifest. Never throws for a
/// missing or bad file: it becomes a problem.
ReviewPanel write_review_panel(const std::string& results_dir, const ReviewOptions& options);

}  // namespace rgbd
