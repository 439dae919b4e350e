// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace doaslam::vo {

/// ORB extractor settings; defaults are ORB-SLAM2's TUM settings (ALGORITHMS.md §6.1).
struct OrbOptions {
  int num_features = 1000;          // keypoints kept over all levels
  double scale_factor = 1.2;        // scale between consecutive pyramid levels
  int num_levels = 8;               // pyramid levels
  int initial_fast_threshold = 20;  // FAST threshold tried first in each grid cell
  int min_fast_threshold = 7;       // FAST threshold for cells where the first finds nothing
  int cell_size_px = 30;            // side of the FAST grid cells
  void Validate() const;
};

/// What becomes of the keypoints inside an exclusion mask (ALGORITHMS.md §6.1).
enum class MaskedKeypoints {
  kDrop,  // none is returned, so the free area has the whole budget
  kFlag,  // returned as well, spread over the mask with a budget of their own, and flagged
};

/// Keypoints and their rBRIEF descriptors.
struct OrbFeatures {
  std::vector<cv::KeyPoint> keypoints;  // level-0 pixels (as in the input image), octave = level,
                                        // angle in degrees, size 31 * scale
  cv::Mat descriptors;                  // CV_8U, 32 bytes per keypoint, row i for keypoint i
  std::vector<bool> in_mask;            // per keypoint: inside the exclusion mask (kFlag only)
};

/// ORB-SLAM2-style extractor (ALGORITHMS.md §6.1): pyramid, FAST on a grid with a threshold
/// fallback, quadtree spreading per level, intensity-centroid orientation, rBRIEF via
/// cv::ORB::compute. Buffers are reused between calls, so an instance is not shared between
/// threads.
class OrbExtractor {
 public:
  explicit OrbExtractor(const OrbOptions& options = {});

  /// `gray` CV_8UC1; `exclusion_mask` empty or CV_8UC1 of the same size, non-zero = excluded:
  /// with kDrop no returned keypoint has its level-0 pixel inside the mask; with kFlag the free
  /// keypoints are the same and those inside follow them, flagged. Throws InputError on wrong
  /// types.
  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& exclusion_mask = cv::Mat(),
                      MaskedKeypoints masked = MaskedKeypoints::kDrop);

  const OrbOptions& Options() const { return options_; }
  /// scale_factor^level for each level.
  const std::vector<double>& Scales() const { return scales_; }

 private:
  /// The level's spread keypoints outside the mask and, when `masked` is non-null, inside it.
  std::vector<cv::KeyPoint> DetectLevel(int level, const cv::Mat& exclusion_mask,
                                        std::vector<cv::KeyPoint>* masked) const;
  float Orientation(const cv::Mat& image, cv::Point2f pt) const;

  OrbOptions options_;
  std::vector<double> scales_;
  std::vector<int> features_per_level_;
  std::vector<int> umax_;  // half-widths of the radius-15 orientation patch per row
  std::vector<cv::Mat> pyramid_;
  cv::Ptr<cv::ORB> orb_;
};

}  // namespace doaslam::vo
