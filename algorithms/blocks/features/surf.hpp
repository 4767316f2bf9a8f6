#pragma once
// SURF: Speeded-Up Robust Features (Bay, Ess, Tuytelaars, Van Gool, CVIU 110(3), 2008), written here
// because Debian's OpenCV ships without the non-free xfeatures2d module. It is an ordinary
// cv::Feature2D, so it plugs into cv::BFMatcher / cv::FlannBasedMatcher like OpenCV's own SURF:
//
//   rgbd::blocks::Surf surf({.hessian_threshold = 100});
//   surf.detectAndCompute(grey, cv::noArray(), keypoints, descriptors);   // or detect_and_describe(grey)
//
// Keypoint conventions (the same as OpenCV's SURF, so keypoints are interchangeable):
//   size     = side of the box filter that found it (9 at the first level); scale s = 1.2 * size / 9
//   angle    = dominant orientation in degrees [0, 360), image axes (x right, y down); 0 when upright
//   response = det(H_approx) at the detection, class_id = sign of the Laplacian (+1 / -1),
//   octave   = the octave index.
// Descriptors: CV_32F, 64 per row, unit length (sec. 4.3).
// Detection: surf_hessian.cpp; orientation and descriptor: surf_descriptor.cpp.
#include <vector>

#include <opencv2/features2d.hpp>

#include "algorithms/blocks/features/sift_features.hpp"  // Features2D

namespace rgbd::blocks {

class Surf : public cv::Feature2D {
 public:
  struct Setting {
    /// Keep blobs whose normalised det(H_approx) exceeds this, on 0..255 grey values (OpenCV's
    /// hessianThreshold scale). 100: ~630 blobs on an fr1/xyz frame, ~520 on the synthetic texture.
    double hessian_threshold = 100.0;
    int octaves = 4;       ///< sec. 4.1: four octaves
    int intervals = 4;     ///< filter sizes per octave (9, 15, 21, 27 in the first): 2 scales searched
    int initial_step = 1;  ///< sampling step of the first octave in pixels, doubled every octave (sec. 4.1)
    bool upright = false;  ///< U-SURF (sec. 4.2, last paragraph): skip orientation assignment
    int max_features = 0;  ///< keep the N strongest responses; 0 = all
  };

  Surf() = default;
  explicit Surf(Setting setting) : setting_(setting) {}
  const Setting& setting() const { return setting_; }

  /// Detection, then description; grey CV_8UC1. Keypoints sorted by descending response.
  Features2D detect_and_describe(const cv::Mat& grey) const;

  /// Fast-Hessian detection only (sec. 3): orientation not yet assigned (angle = -1 unless upright).
  std::vector<cv::KeyPoint> detect_blobs(const cv::Mat& grey) const;

  /// Orientation (sec. 4.2, skipped when upright) and 64-d descriptor (sec. 4.3) at given keypoints,
  /// for instance Harris corners (paper 004): size sets the scale as above (<= 0: 9, s = 1.2), and a
  /// keypoint from elsewhere gets its Laplacian sign computed here. Updates angle and class_id.
  cv::Mat describe(const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints) const;

  // cv::Feature2D interface.
  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool useProvidedKeypoints = false) override;
  int descriptorSize() const override { return 64; }
  int descriptorType() const override { return CV_32F; }
  int defaultNorm() const override { return cv::NORM_L2; }
  cv::String getDefaultName() const override { return "rgbd.SURF"; }

 private:
  Setting setting_;
};

/// Sec. 4.3 ("Fast indexing for matching"): only features with the same sign of the Laplacian can match.
/// A mask for cv::DescriptorMatcher (rows: query, columns: train) that allows only those pairs.
cv::Mat same_laplacian_mask(const std::vector<cv::KeyPoint>& query, const std::vector<cv::KeyPoint>& train);

}  // namespace rgbd::blocks
