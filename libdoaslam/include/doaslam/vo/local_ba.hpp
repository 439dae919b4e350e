// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/local_map.hpp"

namespace doaslam::vo {

/// Windowed bundle adjustment settings (ORB-SLAM2 LocalBundleAdjustment, ALGORITHMS.md §6.6).
struct LocalBaOptions {
  int robust_iterations = 5;   // Levenberg-Marquardt iterations with the Huber kernel
  int final_iterations = 10;   // iterations without kernel after dropping the outliers
  double chi2_mono = 5.991;    // 95 % gate, 2 DoF
  double chi2_stereo = 7.815;  // 95 % gate, 3 DoF
  // sigma of a depth's virtual disparity bf/z (a structured-light sensor quantises its disparity
  // to 1/8 px; ORB-SLAM2 gives the virtual right coordinate the keypoint's sigma instead)
  double disparity_sigma_px = 0.25;
  int fixed_keyframes = 1;     // oldest window keyframes held fixed (fixes the gauge)
  void Validate() const;
};

struct LocalBaResult {
  bool ran = false;       // false with fewer than fixed_keyframes + 1 keyframes
  int num_residuals = 0;  // observations in the problem
  int num_outliers = 0;   // observations removed after the robust stage
};

/// Refines the poses of the window's keyframes (but the oldest `fixed_keyframes`) and the points
/// they observe, with reprojection residuals scaled by 1/1.2^octave and disparity residuals by
/// 1/disparity_sigma_px (Ceres, one thread, deterministic). Outlier observations (chi2 above the
/// gates, or behind the camera) are removed from the keyframes and points.
LocalBaResult RunLocalBa(LocalMap& map, const PinholeCamera& camera, double bf,
                         const std::vector<double>& scales, const LocalBaOptions& options = {});

}  // namespace doaslam::vo
