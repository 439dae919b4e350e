// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// An RGB-D keypoint as a virtual stereo observation (ORB-SLAM2's RGB-D mode): its depth is the
// disparity bf/depth of a right camera bf/fx metres to the right, which the pose optimisation and
// the local BA weigh with the depth sensor's sigma (ALGORITHMS.md §6.4, §6.6).
#pragma once

namespace doaslam::vo {

struct VirtualStereo {
  double bf_px_m = 40.0;  // virtual baseline times fx (ORB-SLAM2's TUM bf)
  // sigma of a measured disparity bf/depth; ORB-SLAM2 gives the virtual right coordinate
  // u - bf/depth the keypoint's sigma instead, which shares u's error (ALGORITHMS.md §6.4)
  double disparity_sigma_px = 1.0;
  void Validate() const;

  /// Whitened disparity residual (bf/z - (u - u_right)) / sigma_d of a point at inverse depth
  /// `inv_z_per_m` against a keypoint at column `u_px` whose virtual right coordinate is
  /// `u_right_px` = u - bf/depth. T is double or a Ceres Jet.
  template <typename T>
  T DisparityResidual(const T& inv_z_per_m, double u_px, double u_right_px) const {
    return (T(bf_px_m) * inv_z_per_m - T(u_px - u_right_px)) / T(disparity_sigma_px);
  }
};

}  // namespace doaslam::vo
