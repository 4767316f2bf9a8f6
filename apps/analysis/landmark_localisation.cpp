#include "apps/analysis/landmark_localisation.hpp"

#include <cmath>

#include "harness/core/error.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"

namespace rgbd {

namespace {

const LandmarkLocaliser& landmark_step(const RegistrationMethod& method, const std::string& key) {
  const auto* step = dynamic_cast<const LandmarkLocaliser*>(&method);
  if (!step)
    throw ConfigError((key.empty() ? std::string("the method given") : "method '" + key + "'") +
                      " does not localise from landmarks (it offers no LandmarkLocaliser)");
  return *step;
}

}  // namespace

std::unique_ptr<RegistrationMethod> make_localiser(const Registry& registry, const std::string& key,
                                                   const std::map<std::string, std::string>& params) {
  std::unique_ptr<RegistrationMethod> m = registry.create(key, params);
  landmark_step(*m, key);
  return m;
}

std::vector<LocalisationRow> localise_frames(RegistrationMethod& method, const Sequence& seq) {
  const LandmarkLocaliser& localiser = landmark_step(method, "");  // the caller holds no registry key
  const SequenceInfo info = sequence_info(seq);
  if (info.landmark_library.empty())
    throw InputError(seq.root +
                     ": no landmarks.txt, so no landmark to localise by (the synthetic generator writes one)");
  method.begin_sequence(info);
  std::vector<LocalisationRow> rows;
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    if (!seq.frames[i].gt_pose) continue;
    const RgbdFrame frame = load_frame(seq, i);
    StageTimes times;
    LocalisationRow row;
    row.frame = i;
    row.landmarks = localiser.range_landmarks(frame, seq.intrinsics, times);
    row.truth = seq.frames[i].gt_pose->translation().head<2>();
    for (const auto& l : row.landmarks) row.true_distances.push_back((l.landmark_xy - row.truth).norm());
    row.calculated = localiser.locate(row.landmarks);
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

/// Paper 001 Tables I and II (the two tables print the same rows): per case the three landmarks, the
/// measured distances with the calculated position, then the distances and position of the standard.
struct PublishedCase {
  const char* landmarks;
  const char* measured;
  double calc_x, calc_y;
  const char* standard;
  double std_x, std_y;
};
const PublishedCase kPaper[] = {
    {"(450,1205), (150,1065), (300,903)", "2700, 4050, 4400", 294.781, 356.166, "2030, 4045, 4450", 297.513, 337.561},
    {"(450,1205), (150,1065), (300,903)", "3900, 4400, 4400", 246.527, 504.365, "3890, 4420, 4442", 292.938, 506.473},
    {"(600,1050), (300,900), (450,1200)", "3050, 3000, 3000", 473.689, 244.784, "2920, 2980, 2985", 438.389, 298.139},
};

}  // namespace

LocalisationSummary summarise_localisation(const std::vector<LocalisationRow>& rows) {
  LocalisationSummary s;
  s.frames = rows.size();
  double all = 0;
  for (const auto& r : rows)
    if (r.calculated) {
      ++s.localised;
      all += (*r.calculated - r.truth).norm();
    }
  s.mean_error_m = s.localised ? all / double(s.localised) : NAN;
  return s;
}

std::string localisation_summary_csv(const LocalisationSummary& s) {
  return "frames,localised,mean_error_m\n" + std::to_string(s.frames) + "," + std::to_string(s.localised) + "," +
         format_fixed(s.mean_error_m, 6) + "\n";
}

std::string localisation_table(const std::vector<LocalisationRow>& rows, size_t places) {
  std::vector<const LocalisationRow*> fixed;
  for (const auto& r : rows)
    if (r.calculated) fixed.push_back(&r);
  std::vector<const LocalisationRow*> shown = fixed;
  if (places > 0 && fixed.size() > places) {
    shown.clear();
    for (size_t i = 0; i < places; ++i)
      shown.push_back(fixed[i * (fixed.size() - 1) / std::max<size_t>(1, places - 1)]);
  }
  auto m = [](double v) { return format_fixed(v, 3); };
  MarkdownTable ours({"frame", "landmark (x, y) [m]: measured / true distance [m]", "calculated (x, y) [m]",
                      "true (x, y) [m]", "error [cm]"},
                     "rlllr");
  double sum = 0;
  for (const auto* r : shown) {
    std::string cells;
    for (size_t i = 0; i < r->landmarks.size(); ++i)
      cells += (i ? "; " : "") + std::string("L") + std::to_string(r->landmarks[i].id) + " (" +
               m(r->landmarks[i].landmark_xy.x()) + ", " + m(r->landmarks[i].landmark_xy.y()) +
               "): " + m(r->landmarks[i].distance) + " / " + m(r->true_distances[i]);
    const double err = (*r->calculated - r->truth).norm();
    sum += err;
    ours.row({std::to_string(r->frame), cells, "(" + m(r->calculated->x()) + ", " + m(r->calculated->y()) + ")",
              "(" + m(r->truth.x()) + ", " + m(r->truth.y()) + ")", format_fixed(100 * err, 1)});
  }
  std::string md =
      ours.str() + "\n" + std::to_string(fixed.size()) + " of " + std::to_string(rows.size()) +
      " frames recognised >= 3 landmarks. Mean position error: " +
      format_fixed(shown.empty() ? NAN : 100 * sum / double(shown.size()), 1) + " cm over the rows shown, " +
      format_fixed(100 * summarise_localisation(rows).mean_error_m, 1) +
      " cm over all localised frames.\n\n"
      "Published (paper 001 Tables I and II print the same rows; coordinates and distances as printed, units not "
      "stated). The last column is not the paper's: it is our distance between its calculated and standard "
      "positions, in its unstated units:\n\n";
  MarkdownTable paper({"case", "landmarks (x, y)", "measured distances", "calculated position", "standard distances",
                       "standard position", "distance between them (ours, from the printed positions)"},
                      "rlllllr");
  int n = 0;
  for (const auto& c : kPaper)
    paper.row({std::to_string(++n), c.landmarks, c.measured,
               "(" + format_fixed(c.calc_x, 3) + ", " + format_fixed(c.calc_y, 3) + ")", c.standard,
               "(" + format_fixed(c.std_x, 3) + ", " + format_fixed(c.std_y, 3) + ")",
               format_fixed(std::hypot(c.calc_x - c.std_x, c.calc_y - c.std_y), 1)});
  return md + paper.str();
}

std::string localisation_csv(const std::vector<LocalisationRow>& rows) {
  std::string csv = "frame,landmarks,localised,calculated_x_m,calculated_y_m,true_x_m,true_y_m,error_m\n";
  for (const auto& r : rows) {
    csv += std::to_string(r.frame) + "," + std::to_string(r.landmarks.size()) + "," + (r.calculated ? "1" : "0") + ",";
    csv +=
        r.calculated ? format_fixed(r.calculated->x(), 6) + "," + format_fixed(r.calculated->y(), 6) : std::string(",");
    csv += "," + format_fixed(r.truth.x(), 6) + "," + format_fixed(r.truth.y(), 6) + ",";
    if (r.calculated) csv += format_fixed((*r.calculated - r.truth).norm(), 6);
    csv += "\n";
  }
  return csv;
}

}  // namespace rgbd
