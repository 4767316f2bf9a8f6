#include "algorithms/blocks/features/landmark_recognition.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/blocks/matching/flann_matching.hpp"
#include "harness/core/error.hpp"

namespace rgbd::blocks {

LandmarkLibrary load_landmark_library(const std::string& path, const Surf& surf) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the landmark library");
  LandmarkLibrary lib;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    LandmarkLibrary::Entry e;
    std::string image;
    if (!(s >> e.id >> e.center.x() >> e.center.y() >> e.center.z() >> e.normal.x() >> e.normal.y() >> e.normal.z() >>
          e.size >> image))
      throw InputError(path + ":" + std::to_string(n) + ": expected 'id cx cy cz nx ny nz size image'");
    const std::string image_path = (std::filesystem::path(path).parent_path() / image).string();
    const cv::Mat grey = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
    if (grey.empty()) throw InputError(image_path + ": cannot read the landmark image");
    e.image_size = grey.size();
    e.features = surf.detect_and_describe(grey);
    if (e.features.keypoints.size() < 4) throw InputError(image_path + ": the landmark image has no SURF features");
    lib.entries.push_back(std::move(e));
  }
  return lib;
}

std::vector<LandmarkSighting> LandmarkRecogniser::recognise(const LandmarkLibrary& library, const Features2D& frame,
                                                            const cv::Size& frame_size) const {
  std::vector<LandmarkSighting> out;
  if (frame.keypoints.size() < 4) return out;
  FlannRatioMatcher matcher;
  matcher.setting.ratio = setting.ratio;
  for (const auto& e : library.entries) {
    const auto matches =
        matcher.match(e.features.descriptors, e.features.keypoints, frame.descriptors, frame.keypoints);
    if (int(matches.size()) < setting.min_inliers) continue;
    std::vector<cv::Point2f> from, to;
    for (const auto& m : matches) {
      from.push_back(e.features.keypoints[size_t(m.queryIdx)].pt);
      to.push_back(frame.keypoints[size_t(m.trainIdx)].pt);
    }
    std::vector<unsigned char> mask;
    const cv::Mat H = cv::findHomography(from, to, cv::RANSAC, setting.reprojection_px, mask, 2000, 0.995);
    if (H.empty()) continue;
    const int inliers = cv::countNonZero(mask);
    if (inliers < setting.min_inliers) continue;
    const float w = float(e.image_size.width), h = float(e.image_size.height);
    std::vector<cv::Point2f> points{{w / 2.f, h / 2.f}, {0, 0}, {w, 0}, {w, h}, {0, h}}, mapped;
    cv::perspectiveTransform(points, mapped, H);
    const cv::Point2f c = mapped[0];
    if (!(c.x >= 0 && c.y >= 0 && c.x < float(frame_size.width) && c.y < float(frame_size.height))) continue;
    out.push_back({e.id, c, {mapped.begin() + 1, mapped.end()}, int(matches.size()), inliers});
  }
  return out;
}

}  // namespace rgbd::blocks
