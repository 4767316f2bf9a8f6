#pragma once
// Landmark recognition by SURF matching (paper 001 sec. III.C, after Bay et al. 2008): each landmark of
// a library is an image with a known position; a frame's SURF features are matched to each landmark
// image's (FLANN, ratio test, same Laplacian sign), a RANSAC homography (cv::findHomography) from the
// landmark image to the frame keeps the consistent matches, and the landmark counts as recognised with
// enough of them. Its centre in the frame is the image centre carried through the homography: the
// point whose depth gives the distance to the landmark.
//
// The library on disk is the synthetic generator's landmarks.txt (id, centre x y z, normal, size,
// image path relative to the file), the same layout a user can write for real posters.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/blocks/features/surf.hpp"

namespace rgbd::blocks {

struct LandmarkLibrary {
  struct Entry {
    int id = 0;
    Eigen::Vector3d center;  ///< world frame (x, y on the floor, z up), metres
    Eigen::Vector3d normal;  ///< into the room
    double size = 0;         ///< printed side (m)
    cv::Size image_size;
    Features2D features;  ///< SURF of the landmark image
  };
  std::vector<Entry> entries;
};

/// Reads landmarks.txt and its images and describes each with `surf`. InputError naming the file and
/// line on a malformed line, an unreadable image or an image without features.
LandmarkLibrary load_landmark_library(const std::string& landmarks_txt, const Surf& surf);

struct LandmarkSighting {
  int id = 0;
  cv::Point2f centre_px;                ///< the landmark image's centre in the frame
  std::vector<cv::Point2f> corners_px;  ///< its corners (top left, top right, bottom right, bottom left)
  int matches = 0;                      ///< ratio-test matches
  int inliers = 0;                      ///< consistent with the homography
};

struct LandmarkRecogniser {
  struct Setting {
    double ratio = 0.75;           ///< Lowe's ratio test
    int min_inliers = 12;          ///< homography inliers needed to call a landmark recognised
    double reprojection_px = 4.0;  ///< RANSAC homography threshold
  };
  Setting setting;

  /// The recognised landmarks of a frame, by library order; the centre must fall inside the frame.
  std::vector<LandmarkSighting> recognise(const LandmarkLibrary& library, const Features2D& frame,
                                          const cv::Size& frame_size) const;
};

}  // namespace rgbd::blocks
