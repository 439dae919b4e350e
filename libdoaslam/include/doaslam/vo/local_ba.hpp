// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/local_map.hpp"
#include "doaslam/vo/virtual_stereo.hpp"

namespace doaslam::vo {

/// Windowed bundle adjustment settings (ORB-SLAM2 LocalBundleAdjustment, ALGORITHMS.md §6.6).
struct LocalBaOptions {
  int robust_iterations = 5;   // Levenberg-Marquardt iterations with the Huber kernel
  int final_iterations = 10;   // iterations without kernel after dropping the outliers
  double chi2_mono = 5.991;    // 95 % gate, 2 DoF
  double chi2_stereo = 7.815;  // 95 % gate, 3 DoF
  int fixed_keyframes = 1;     // oldest window keyframes held fixed (fixes the gauge)
  void Validate() const;
};

struct LocalBaResult {
  bool ran = false;       // false with fewer than fixed_keyframes + 1 keyframes
  int num_residuals = 0;  // observations in the problem
  int num_outliers = 0;   // observations removed after the robust stage
};

/// Refines the poses of the window's keyframes (but the oldest `fixed_keyframes`) and the points
/// they observe, with reprojection residuals scaled by 1/1.2^octave and `stereo`'s disparity
/// residuals (Ceres, one thread, deterministic). Outlier observations (chi2 above the gates, or
/// behind the camera) are removed from the keyframes and points.
LocalBaResult RunLocalBa(LocalMap& map, const PinholeCamera& camera, const VirtualStereo& stereo,
                         const std::vector<double>& scales, const LocalBaOptions& options = {});

}  // namespace doaslam::vo
