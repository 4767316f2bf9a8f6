#pragma once
// report.html: a results folder's review page, beside report.md (docs/review-page.md). It holds the
// leaderboard (leaderboard_table, the terminal's cells; sortable by any column), every section of report.md
// rendered as HTML, the plots as inline SVG, and for a folder with meshes the 3D review panel
// (review_panel.hpp): each method's mesh of a dataset beside its reference in views whose cameras move
// together, with shaded / colour / error-heatmap / wireframe modes and the trajectories beside the ground
// truth. The page computes nothing but the order of rows; what is missing (summary.json, a mesh, a PLY that
// does not read) is said in it, where it would be.
#include <string>
#include <vector>

#include "harness/report/review_panel.hpp"

namespace rgbd {

struct HtmlReport {
  std::string path;                   ///< the page written
  std::vector<std::string> warnings;  ///< what is missing or unreadable; also listed in the page
  size_t review_copies = 0, review_bytes = 0;
};

/// Writes <results_dir>/report.html (atomically) and the display copies in <results_dir>/review/. Reads
/// report.md, summary.json and runs.csv as `rgbd-bench report` left them; missing ones become warnings.
HtmlReport write_html_report(const std::string& results_dir, const ReviewOptions& options);

}  // namespace rgbd
