#pragma once
// Paper 001 Tables I and II: the robot's position from three (or more) recognised landmarks, measured
// vs true. For chosen frames of a synthetic sequence with a landmark library: each recognised landmark's
// floor position, its distance measured from the depth image beside the true distance (from the
// ground-truth camera position), the position trilateration gives (eqs 3-5) and the true one. The method
// is any registered one that offers harness/method/landmark_localiser.hpp (micp does); this file names none.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "harness/io/dataset.hpp"
#include "harness/method/landmark_localiser.hpp"
#include "harness/registry/registry.hpp"

namespace rgbd {

struct LocalisationRow {
  size_t frame = 0;
  std::vector<LandmarkRange> landmarks;
  std::vector<double> true_distances;               ///< m, per landmark
  std::optional<Eigen::Vector2d> calculated;        ///< nullopt: fewer than 3 landmarks or no fix
  Eigen::Vector2d truth = Eigen::Vector2d::Zero();  ///< ground-truth camera position on the floor
};

/// Every frame of the sequence (frames with ground truth), localised by the method's landmark step
/// (LandmarkLocaliser) with the sequence's landmark library (begin_sequence). The truth only fills the
/// rows' `truth` columns. ConfigError if the method offers no LandmarkLocaliser.
std::vector<LocalisationRow> localise_frames(RegistrationMethod& method, const Sequence& seq);

/// The method `key` built through the registry with the given parameters (a results folder's config
/// entry, or --param overrides): ConfigError if it cannot localise from landmarks or a value is invalid.
std::unique_ptr<RegistrationMethod> make_localiser(const Registry& registry, const std::string& key,
                                                   const std::map<std::string, std::string>& params);

/// Markdown: `places` localised frames evenly spread (0: all), each with its landmarks, measured and
/// true distances, calculated and true position and the error; then the paper's three cases.
std::string localisation_table(const std::vector<LocalisationRow>& rows, size_t places);

/// Over every localised frame: how many there are of how many, and the mean distance of the calculated
/// from the true floor position (NaN with none). The table's "over all localised frames" figure.
struct LocalisationSummary {
  size_t frames = 0, localised = 0;
  double mean_error_m = 0;
};
LocalisationSummary summarise_localisation(const std::vector<LocalisationRow>& rows);
/// localisation_summary.csv: its one row (frames, localised, mean_error_m), what the reproduction report reads.
std::string localisation_summary_csv(const LocalisationSummary& s);

/// One CSV row per frame (every frame, localised or not): frame, landmarks recognised, localised (0/1),
/// calculated and true floor position (m), error (m; empty when not localised). What the claims of
/// paper 001 are decided from (paper/claims/001.yaml), so that no script reads the Markdown back.
std::string localisation_csv(const std::vector<LocalisationRow>& rows);

}  // namespace rgbd
