// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/orb_extractor.hpp"

namespace doaslam::vo {

using Descriptor = std::array<std::uint8_t, 32>;  // 256-bit rBRIEF

/// Hamming distance between two 256-bit descriptors.
int HammingDistance(const Descriptor& a, const Descriptor& b);

/// One RGB-D frame's features with depth and virtual-stereo coordinates (ORB-SLAM2 Frame,
/// ALGORITHMS.md §6.2). Pixel coordinates are undistorted; depth was read at the distorted pixel.
struct Frame {
  double t_s = 0.0;                     // timestamp, seconds
  std::vector<cv::KeyPoint> keypoints;  // as detected (distorted image), level 0
  std::vector<Eigen::Vector2d> uv;      // undistorted pixel of each keypoint
  std::vector<double> depth_m;          // z in metres, or -1 without depth
  std::vector<double> u_right;          // virtual right u = u - bf/z, or -1
  std::vector<Descriptor> descriptors;  // one per keypoint
  std::vector<int> octave;              // pyramid level per keypoint
  std::vector<bool> in_mask;            // inside the exclusion mask (MaskedKeypoints::kFlag):
                                        // matches confirmed map points only, makes none

  std::size_t Size() const { return keypoints.size(); }
  /// Keypoints whose undistorted pixel lies within `radius_px` of (u, v) and whose level is in
  /// [min_level, max_level] (max_level < 0: no upper bound).
  std::vector<int> FeaturesInArea(double u, double v, double radius_px, int min_level,
                                  int max_level) const;

  // 64x48 grid over the undistorted image bounds for area queries
  static constexpr int kGridCols = 64;
  static constexpr int kGridRows = 48;
  double min_u = 0.0, min_v = 0.0, max_u = 0.0, max_v = 0.0;  // undistorted image bounds
  std::vector<std::vector<int>> grid;                         // kGridRows * kGridCols cells
};

/// Builds a Frame: undistorts keypoints (cv::undistortPoints), reads depth_m (CV_32F, 0 = none)
/// at the distorted pixel, and sets u_right with `bf` = virtual baseline x fx (pixels x metres).
/// Throws InputError unless depth_m is CV_32F of the camera's size and `features` has one mask flag
/// and one 32-byte CV_8U descriptor row per keypoint.
Frame MakeFrame(OrbFeatures features, const cv::Mat& depth_m, const PinholeCamera& camera,
                double bf, double t_s);

}  // namespace doaslam::vo
