#pragma once
// What the review page's 3D panel shows of a results folder, found from what the folder holds:
//  - meshes/index.json, where `rgbd-bench mesh` lists per dataset its references and each method's meshes
//    per algorithm, their per-vertex error, the heatmap's range, the trajectories and shared views (the
//    contract is docs/review-page.md);
//  - otherwise the folders of today: meshes/<method>__<dataset>__<algorithm>.ply with mesh_stats.csv,
//    maps/*.ply (fused clouds, shown as points) and trajectories/*.txt.
// Nothing is read here but names and the index: the files are opened when the page is written, and each
// one missing or unreadable becomes a line in the page, never an error of the report.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rgbd {

/// One mesh or cloud of a view, for one algorithm ("advancing_front", "tsdf", ..., or "map" for a cloud).
struct ReviewItem {
  std::string algorithm;
  std::string ply;             ///< path from the results folder; "" when none was made
  std::string error_property;  ///< float vertex property with the distance to the reference [m], or ""
  std::string error_sidecar;   ///< float32 file with one error per vertex (path from the results folder), or ""
  std::string problem;         ///< why it cannot be shown (meshing failed, ...); "" when it can
};

/// One panel of a dataset: its reference, or one method.
struct ReviewView {
  std::string label;
  bool reference = false;
  std::vector<ReviewItem> items;
  std::string estimate;     ///< TUM trajectory, path from the results folder ("" for none)
  std::string groundtruth;  ///< TUM trajectory in the meshes' frame ("" for none: read from the dataset)
};

struct NamedView {
  std::string name;
  std::array<double, 3> eye{}, target{}, up{};
};

struct ReviewDataset {
  std::string name;
  std::vector<ReviewView> views;  ///< references first
  std::optional<std::array<double, 2>> heat_range_m;
  std::vector<NamedView> cameras;
  /// Whether the PLYs and trajectories are already in one frame (the index says so); otherwise each
  /// method's are in its own estimate's frame and the page places them by the first frame's true pose.
  bool common_frame = false;
};

struct ReviewIndex {
  std::string source;  ///< "meshes/index.json", or what the fallback read
  std::vector<ReviewDataset> datasets;
  std::vector<std::string> problems;  ///< unreadable index and the like
};

/// From meshes/index.json when there is one, else from the folders of today; no dataset when the folder
/// holds neither meshes nor maps.
ReviewIndex find_review_items(const std::string& results_dir);

}  // namespace rgbd
