#include "algorithms/micp/micp.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/estimate/trilateration.hpp"
#include "algorithms/blocks/filters/mls_smoothing.hpp"
#include "algorithms/blocks/filters/outlier_removal.hpp"
#include "algorithms/blocks/filters/voxel_grid.hpp"
#include "algorithms/blocks/matching/flann_matching.hpp"
#include "algorithms/blocks/matching/matched_points.hpp"
#include "algorithms/blocks/points/pcl_cloud.hpp"
#include "harness/core/backproject.hpp"
#include "harness/core/error.hpp"

namespace rgbd {
namespace {

/// What the global step needs of a pair: its heading change (eq 9), accumulated by eq 10.
struct MicpPair : PairPayload {
  double theta_deg = 0;
};

/// Median of the valid depths in a (2r+1)^2 window: the landmark centre's depth, robust to one bad pixel.
float median_depth(const cv::Mat& depth, cv::Point2f c, int r) {
  std::vector<float> v;
  for (int y = int(std::lround(c.y)) - r; y <= int(std::lround(c.y)) + r; ++y)
    for (int x = int(std::lround(c.x)) - r; x <= int(std::lround(c.x)) + r; ++x)
      if (const float z = depth_at(depth, x, y); z > 0.f) v.push_back(z);
  if (v.empty()) return 0.f;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Eq 2: robot pose on the floor plane.
Pose robot_to_global(double x, double y, double theta) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

blocks::ColorCloud::Ptr filter_chain(blocks::ColorCloud::Ptr cloud, const Micp::Setting& s, double voxel) {
  cloud = blocks::voxel_downsample(cloud, voxel);
  cloud = blocks::remove_statistical_outliers(cloud, s.sor_neighbours, s.sor_std);
  if (s.mls) cloud = blocks::mls_smooth(cloud, s.mls_radius, s.mls_order);
  return cloud;
}

}  // namespace

const ParamTable<Micp::Setting>& Micp::parameters() {
  static const auto table =
      ParamTable<Setting>({"micp",
                           "filter chain, SURF landmark trilateration + SVD heading, ICP against the map with a "
                           "fitness gate",
                           "paper 001 (An MICP Algorithm for 3D Map Reconstruction Based on 3D Cloud Information of "
                           "Landmarks), secs. II-III"})
          .add("pass_through_m", RGBD_FIELD(pass_through_m), "sec. II.B: drop depth beyond this (m)", tuned::kPaper,
               Range::above(0))
          .add("voxel", RGBD_FIELD(voxel), "sec. II.B: voxel grid leaf (m)", tuned::kPaper, Range::above(0))
          .add("sor_neighbours", RGBD_FIELD(sor_neighbours), "sec. II.B: statistical outlier removal, neighbours",
               tuned::kPaper, Range::at_least(1))
          .add("sor_std", RGBD_FIELD(sor_std), "sec. II.B: statistical outlier removal, standard deviations",
               tuned::kPaper, Range::above(0))
          .add("mls", RGBD_FIELD(mls), "sec. II.B: MLS surface smoothing", tuned::kPaper)
          .add("mls_radius", RGBD_FIELD(mls_radius), "MLS search radius (m); the paper gives none: 3 voxels",
               tuned::kDesign, Range::above(0))
          .add("landmarks", RGBD_FIELD(landmarks),
               "landmark library: auto (the dataset's landmarks.txt if it has one), off (landmark-free), or a "
               "landmarks.txt path",
               tuned::kDesign)
          .add("camera_height", RGBD_FIELD(camera_height), "sec. III.A: Kinect height above the floor (m)",
               tuned::kPaper)
          .add("min_landmark_inliers", RGBD_FIELD(recognition.min_inliers),
               "homography inliers for a landmark to count as recognised; the paper gives none", tuned::kDesign,
               Range::at_least(4))
          .add("icp_max_distance", RGBD_FIELD(icp.max_correspondence_distance),
               "ICP correspondence distance (m); the paper gives none: two 5 cm voxels", tuned::kDesign,
               Range::above(0))
          .add("icp_iterations", RGBD_FIELD(icp.max_iterations), "ICP iterations", tuned::kDesign, Range::at_least(0))
          .add("normalise_contrast", RGBD_FIELD(normalise_contrast),
               "stretch each frame to the full grey range before SURF (low light); not in the paper", tuned::kDesign)
          .add("pair_icp", RGBD_FIELD(pair_icp),
               "refine each pair's SURF motion by point-to-point ICP of the filtered clouds (measured: worse, see "
               "micp.cpp)",
               tuned::kDesign)
          .add("fitness_threshold", RGBD_FIELD(fitness_threshold),
               "sec. II.C.3: PCL fitness score accepting a cloud (m^2)", tuned::kPaper, Range::above(0))
          .add("fitness_gate", RGBD_FIELD(fitness_gate), "sec. II.C: the acceptance test; false inserts every cloud",
               tuned::kPaper)
          .add("force_after", RGBD_FIELD(force_after),
               "sec. II.C.3: consecutive rejections before a cloud goes in anyway", tuned::kPaper, Range::at_least(0))
          .add("map_voxel", RGBD_FIELD(map_voxel), "sec. II.C.3: map re-sampling voxel (m)", tuned::kPaper,
               Range::above(0));
  return table;
}

Pose Micp::kinect_to_robot() const {
  Pose T = Pose::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // eq 1
  T.translation() = Eigen::Vector3d(0, 0, setting_.camera_height);
  return T;
}

void Micp::begin_sequence(const SequenceInfo& sequence) {
  library_.reset();
  if (setting_.landmarks == "off") return;
  const std::string path = setting_.landmarks == "auto" ? sequence.landmark_library : setting_.landmarks;
  if (path.empty()) return;  // auto, and the dataset ships no landmarks.txt: landmark-free
  auto& lib = libraries_[path];
  if (!lib)
    lib = std::make_shared<blocks::LandmarkLibrary>(blocks::load_landmark_library(path, blocks::Surf{setting_.surf}));
  library_ = lib;
}

blocks::Features2D Micp::surf_features(const RgbdFrame& frame) const {
  cv::Mat grey;
  cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
  // SURF's Hessian threshold is on absolute grey values, so a frame at a third of the light loses most
  // of its blobs (low light: 1 of 60 robot frames saw 3 landmarks, standard light 58). Stretching the
  // frame to the full grey range first makes the threshold relative to the frame's own contrast.
  if (setting_.normalise_contrast) cv::normalize(grey, grey, 0, 255, cv::NORM_MINMAX);
  return blocks::Surf{setting_.surf}.detect_and_describe(grey);
}

std::vector<LandmarkRange> Micp::range_landmarks(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  return range_landmarks(frame, K, surf_features(frame), times);
}

std::vector<LandmarkRange> Micp::range_landmarks(const RgbdFrame& frame, const Intrinsics& K,
                                                 const blocks::Features2D& features, StageTimes& times) const {
  const auto library = library_;
  if (!library) return {};
  ScopedStage stage(times, "landmarks");
  std::vector<LandmarkRange> out;
  for (const auto& s :
       blocks::LandmarkRecogniser{setting_.recognition}.recognise(*library, features, frame.bgr.size())) {
    const float z = median_depth(frame.depth, s.centre_px, 2);
    if (z <= 0.f) continue;  // no depth at the centre: cannot range it
    const auto& e =
        *std::find_if(library->entries.begin(), library->entries.end(), [&](const auto& x) { return x.id == s.id; });
    // Something in front of the poster (furniture) gives the centre pixel its depth, not the poster's:
    // the poster's vertical edges (upright poster, level camera: not foreshortened by the view angle)
    // say how far it is, and a depth more than 15% off that is not the landmark's.
    const double edge_px =
        0.5 * (cv::norm(s.corners_px[3] - s.corners_px[0]) + cv::norm(s.corners_px[2] - s.corners_px[1]));
    const double z_from_size = K.fy * e.size / std::max(edge_px, 1.0);
    if (std::abs(z - z_from_size) > 0.15 * z_from_size) continue;
    LandmarkRange r;
    r.id = s.id;
    r.landmark_xy = e.center.head<2>(), r.normal_xy = e.normal.head<2>().normalized();
    r.camera_point = backproject(K, s.centre_px.x, s.centre_px.y, z);
    r.distance = std::hypot(r.camera_point.x(), r.camera_point.z());
    r.inliers = s.inliers;
    out.push_back(r);
  }
  return out;
}

std::optional<Eigen::Vector2d> Micp::locate(const std::vector<LandmarkRange>& landmarks) const {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> d;
  Eigen::Vector2d guess = Eigen::Vector2d::Zero();  // in front of the landmarks: the room side of their wall
  for (const auto& l : landmarks) {
    p.push_back(l.landmark_xy), d.push_back(l.distance);
    guess += (l.landmark_xy + l.distance * l.normal_xy) / double(landmarks.size());
  }
  const auto fix = blocks::Trilateration{}.solve(p, d, guess);
  if (!fix) return std::nullopt;
  return fix->position;
}

std::unique_ptr<PreparedFrame> Micp::prepare(const RgbdFrame& frame, const Intrinsics& K, StageTimes& times) const {
  auto out = std::make_unique<MicpFrame>();
  {
    ScopedStage stage(times, "filter");
    auto cloud = blocks::rgbd_to_cloud(frame, K, 1, setting_.pass_through_m);  // pass-through at 6 m
    cloud = filter_chain(cloud, setting_, setting_.voxel);
    if (cloud->size() > setting_.second_pass_above)  // sec. III.B: filter again, with a coarser grid
      cloud = filter_chain(cloud, setting_, 2 * setting_.voxel);
    out->points = blocks::xyz_of(*cloud);
  }
  {
    ScopedStage stage(times, "kdtree");
    out->cloud = std::make_shared<blocks::IcpCloud>(out->points);
  }
  {
    ScopedStage stage(times, "surf");
    out->surf = surf_features(frame);
    out->surf_points = backproject_keypoints(K, frame.depth, out->surf.keypoints, /*undistort=*/false);
  }
  out->library = library_ != nullptr;
  out->landmarks = range_landmarks(frame, K, out->surf, times);
  out->keypoints = out->points.size();
  out->counts = {{"landmarks_recognised", double(out->landmarks.size())}};
  return out;
}

PairResult Micp::register_frames(const Frame& target, const Frame& source, const PairContext& ctx) const {
  PairResult r;
  if (source.points.empty() || target.points.empty()) {
    r.failure = "empty cloud after filtering";
    return r;
  }
  // Eqs 6-9: the rotation between consecutive clouds from the SVD of the cross-covariance of matched
  // points, here the frames' SURF features in 3D (FLANN, ratio test) with RANSAC against bad matches,
  // fitted by Umeyama's SVD. That is also the pair's motion. Point-to-point ICP of the filtered clouds
  // runs only when the features give no estimate, or when pair_icp asks for it: on the synthetic robot
  // sequence ICP of the voxel-filtered clouds from identity trades the turn for sideways motion, and ICP
  // started from the features drifts back to that (pair_icp keeps the comparison runnable).
  bool have_features = false;
  {
    ScopedStage stage(r.times, "svd_features");
    const auto matches = blocks::FlannRatioMatcher{}.match(source.surf.descriptors, source.surf.keypoints,
                                                           target.surf.descriptors, target.surf.keypoints);
    std::vector<Eigen::Vector3d> src, dst;
    blocks::matched_points(matches, source.surf_points, target.surf_points, src, dst);
    r.counts.emplace_back("feature_matches", double(src.size()));
    if (src.size() >= 6) {
      const auto est = blocks::RansacRigid{setting_.ransac}.estimate(src, dst, ctx.seed);
      r.counts.emplace_back("feature_inliers", double(est.inliers.size()));
      if (est.ok && est.inliers.size() >= 6) {
        have_features = true;
        r.T_target_source = est.transform;
        r.matches = int(src.size());
        r.inliers = int(est.inliers.size());
      }
    }
  }
  if (!have_features || setting_.pair_icp) {
    ScopedStage stage(r.times, "icp");
    const auto icp = blocks::IcpPointToPoint{setting_.icp}.align(*source.cloud, *target.cloud, r.T_target_source);
    r.counts.emplace_back("icp_fitness_score", icp.fitness_score);
    if (icp.inliers == 0) {
      r.failure = "no SURF motion and ICP found no correspondence within " +
                  std::to_string(setting_.icp.max_correspondence_distance) + " m";
      return r;
    }
    r.T_target_source = icp.transform;
    r.matches = int(source.points.size());
    r.inliers = icp.inliers;
    r.fitness = icp.rmse;
  }
  r.counts.emplace_back("motion_from_features", have_features && !setting_.pair_icp ? 1 : 0);
  // Eq 9 in the robot frame: theta = atan2(R21, R11) of the rotation about the vertical.
  const Eigen::Matrix3d R =
      kinect_to_robot().linear() * r.T_target_source.linear() * kinect_to_robot().linear().transpose();
  const double theta_deg = std::atan2(R(1, 0), R(0, 0)) * 180.0 / M_PI;
  r.counts.emplace_back("theta_deg", theta_deg);
  auto payload = std::make_shared<MicpPair>();
  payload->theta_deg = theta_deg;
  r.payload = std::move(payload);
  r.ok = true;
  return r;
}

namespace {

/// Sec. II.C.3's map: the clouds inserted so far, re-sampled to map_voxel, and its kd-tree for the ICP.
struct MicpMap {
  double voxel = 0.02;
  std::vector<Eigen::Vector3f> points;
  std::unique_ptr<blocks::IcpCloud> cloud;

  void insert(const MicpFrame& f, const Pose& T) {
    blocks::ColorCloud::Ptr c(new blocks::ColorCloud);
    for (const auto& p : points) {
      pcl::PointXYZRGB q;
      q.getVector3fMap() = p;
      c->push_back(q);
    }
    for (const auto& p : f.points) {
      pcl::PointXYZRGB q;
      q.getVector3fMap() = (T.cast<float>() * p);
      c->push_back(q);
    }
    points = blocks::xyz_of(*blocks::voxel_downsample(c, voxel));  // sec. II.C.3: 2 cm re-sampling
  }
  void index() { cloud = std::make_unique<blocks::IcpCloud>(points); }
};

/// What the global step counted (runs.csv global.*).
struct MicpCounts {
  size_t by_landmarks = 0, fallback = 0, accepted = 0, retried = 0, forced = 0, rejected = 0;
};

/// Map initialisation (sec. II.C.1). In landmark mode the poses live in the landmark map's frame: the
/// paper localises the robot before it starts; here the first frame with >= 3 landmarks is localised,
/// its position by trilateration and its heading from the landmarks' bearings (the mean of world
/// bearing minus robot-frame bearing), and the frames before it are placed by the pairwise chain.
/// A sequence in which no frame sees 3 landmarks has no landmark map frame to live in, even where a
/// library exists (a hand-held camera that never faces them): it runs landmark-free, frame 0 at the
/// identity. Predicting such frames by eqs 2 and 11 (a level Kinect at camera_height, turned by theta)
/// while frame 0 stays at the identity put the prediction far off on the `scan` sequences, and the forced
/// inserts of sec. II.C.3 then built the map, and the trajectory, on it. True in landmark mode, with the
/// first frame's pose and the robot's heading there.
bool localise_first_frame(const Micp& m, const SequenceContext& sc, Pose& pose0, double& theta) {
  const Pose K2R = m.kinect_to_robot();
  if (!Micp::frame_of(*sc.frames[0]).library) return false;
  Pose chain = Pose::Identity();  // frame k in frame 0's coordinates
  for (size_t k = 0; k < sc.frames.size(); ++k) {
    if (k > 0 && sc.pairs[k - 1]->ok) chain = chain * sc.pairs[k - 1]->T_target_source;
    const MicpFrame& f = Micp::frame_of(*sc.frames[k]);
    const auto xy = m.locate(f.landmarks);
    if (!xy) continue;
    double s = 0, c = 0;
    for (const auto& l : f.landmarks) {
      const Eigen::Vector3d pr = K2R * l.camera_point;
      const double world = std::atan2(l.landmark_xy.y() - xy->y(), l.landmark_xy.x() - xy->x());
      const double a = world - std::atan2(pr.y(), pr.x());
      s += std::sin(a), c += std::cos(a);
    }
    pose0 = robot_to_global(xy->x(), xy->y(), std::atan2(s, c)) * K2R * chain.inverse();
    const Eigen::Matrix3d R0 = (pose0 * K2R.inverse()).linear();
    theta = std::atan2(R0(1, 0), R0(0, 0));
    return true;
  }
  return false;
}

/// Frame k's predicted pose: the previous pose and the pair's motion (`from_previous`), or in landmark mode
/// eq 10's heading (the pairs' SVD angles accumulated in `theta`) at the landmarks' position (eq 2 + eq 11
/// give T_K^G), the chain's position where the frame sees too few landmarks.
Pose predict(const Micp& m, const MicpFrame& f, const PairResult& pair, const Pose& from_previous, bool landmark_mode,
             double& theta, MicpCounts& n) {
  if (!landmark_mode) {
    ++n.fallback;
    return from_previous;
  }
  const Pose K2R = m.kinect_to_robot();
  if (pair.ok) theta += static_cast<const MicpPair&>(*pair.payload).theta_deg * M_PI / 180.0;
  const Eigen::Vector3d fallback_xyz = (from_previous * K2R.inverse()).translation();
  const auto xy = m.locate(f.landmarks);
  xy ? ++n.by_landmarks : ++n.fallback;
  const Eigen::Vector2d p = xy ? *xy : Eigen::Vector2d(fallback_xyz.head<2>());
  return robot_to_global(p.x(), p.y(), theta) * K2R;
}

/// The MICP step of one frame (sec. II.C.3, Fig. 2): ICP against the map from the prediction, a second
/// pass from the other prediction when the fitness gate refuses the first, and after force_after
/// consecutive refusals the cloud inserted anyway. Returns the frame's pose and whether it joins the map.
std::pair<Pose, bool> align_to_map(const MicpSetting& setting, const MicpFrame& f, const MicpMap& map,
                                   const Pose& prediction, const Pose& from_previous, bool landmark_mode,
                                   int& consecutive_rejections, MicpCounts& n) {
  const blocks::IcpPointToPoint icp{setting.icp};
  auto best = icp.align(*f.cloud, *map.cloud, prediction);
  bool accept = !setting.fitness_gate || best.fitness_score < setting.fitness_threshold;
  if (!accept) {
    // Second MICP pass (Fig. 2) from the other prediction: the pairwise chain when the first came
    // from the landmarks, otherwise from where the first pass ended.
    ++n.retried;
    const auto second = icp.align(*f.cloud, *map.cloud, landmark_mode ? from_previous : best.transform);
    if (second.fitness_score < best.fitness_score) best = second;
    accept = best.fitness_score < setting.fitness_threshold;
  }
  if (accept) {
    ++n.accepted;
    consecutive_rejections = 0;
    return {best.transform, true};
  }
  if (consecutive_rejections >= setting.force_after) {
    // Sec. II.C.3: the last clouds all failed, so this one goes in anyway, and "instead of using the
    // cloud transformed by using the MICP": placed by the prediction (T_K^G, eq 11), not by the ICP
    // alignment that failed the gate. Its pose in the trajectory is that prediction too.
    ++n.forced;
    consecutive_rejections = 0;
    return {prediction, true};
  }
  ++n.rejected;
  ++consecutive_rejections;
  return {best.transform, false};
}

}  // namespace

std::optional<GlobalResult> Micp::optimise(const SequenceContext& sc) const {
  if (sc.frames.empty()) return std::nullopt;
  GlobalResult g;
  MicpCounts n;
  std::vector<Pose> poses(sc.frames.size(), Pose::Identity());
  double theta = 0;
  const bool landmark_mode = localise_first_frame(*this, sc, poses[0], theta);
  if (landmark_mode && locate(frame_of(*sc.frames[0]).landmarks))
    ++n.by_landmarks;
  else
    ++n.fallback;
  MicpMap map;
  map.voxel = setting_.map_voxel;
  // Two stages, each timed in a scope that ends before g is returned (and moved out):
  // "map_align", the ICP of each cloud against the map, and "map_update", re-sampling the map with the cloud
  // and rebuilding its kd-tree (sec. II.C.3), whose cost per frame grows with the map.
  {
    ScopedStage stage(g.times, "map_update");
    map.insert(frame_of(*sc.frames[0]), poses[0]);
    map.index();
  }
  int consecutive_rejections = 0;
  for (size_t k = 1; k < sc.frames.size(); ++k) {
    const MicpFrame& f = frame_of(*sc.frames[k]);
    const PairResult& pair = *sc.pairs[k - 1];
    const Pose from_previous = poses[k - 1] * (pair.ok ? pair.T_target_source : Pose::Identity());
    const Pose prediction = predict(*this, f, pair, from_previous, landmark_mode, theta, n);
    bool insert = false;
    if (f.points.empty()) {
      poses[k] = prediction;
      ++n.rejected;
    } else if (map.points.empty()) {  // the clouds before were all empty (no depth): this one starts the map
      poses[k] = prediction;
      ++n.accepted;
      insert = true;
    } else {
      ScopedStage stage(g.times, "map_align");
      std::tie(poses[k], insert) =
          align_to_map(setting_, f, map, prediction, from_previous, landmark_mode, consecutive_rejections, n);
    }
    if (insert) {
      ScopedStage stage(g.times, "map_update");
      map.insert(f, poses[k]);
      map.index();
    }
  }
  // The runner wants poses relative to the first frame, as the chain is.
  const Pose first_inv = poses.front().inverse();
  for (const Pose& p : poses) g.poses.push_back(first_inv * p);
  g.counts = {{"frames_by_landmarks", double(n.by_landmarks)},
              {"frames_fallback", double(n.fallback)},
              {"clouds_accepted", double(n.accepted)},
              {"clouds_retried", double(n.retried)},
              {"clouds_forced", double(n.forced)},
              {"clouds_rejected", double(n.rejected)},
              {"map_points", double(map.points.size())}};
  return g;
}

}  // namespace rgbd
