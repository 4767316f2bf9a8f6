#include "algorithms/micp/localisation.hpp"

#include "algorithms/blocks/estimate/trilateration.hpp"

namespace rgbd {

std::vector<LocalisationRow> localise_frames(const Micp& micp, const Sequence& seq) {
  std::vector<LocalisationRow> rows;
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    if (!seq.frames[i].gt_pose) continue;
    const RgbdFrame frame = load_frame(seq, i);
    StageTimes times;
    LocalisationRow row;
    row.frame = i;
    row.landmarks = micp.range_landmarks(frame, seq.intrinsics, micp.surf_features(frame), times);
    row.truth = seq.frames[i].gt_pose->translation().head<2>();
    for (const auto& l : row.landmarks) row.true_distances.push_back((l.landmark_xy - row.truth).norm());
    row.calculated = micp.locate(row.landmarks);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace rgbd
