// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/virtual_stereo.hpp"

namespace doaslam::vo {

/// Pose-only optimisation settings (ORB-SLAM2 PoseOptimization, ALGORITHMS.md §6.4).
struct PoseOptimizerOptions {
  int rounds = 4;                 // outlier reclassification rounds, each from the initial pose
  int iterations_per_round = 10;  // Gauss-Newton iterations per round
  double chi2_mono = 5.991;       // 95 % chi-square gate, 2 DoF (u, v)
  double chi2_stereo = 7.815;     // 95 % chi-square gate, 3 DoF (u, v, u_right)
  int robust_rounds = 3;          // rounds that use the Huber kernel (the rest use none)
  int min_edges = 10;             // stop reclassifying below this many inliers
  void Validate() const;
};

/// A map point seen at an undistorted pixel; u_right < 0 means no depth (monocular residual).
struct PoseObservation {
  Eigen::Vector3d p_in_world;
  Eigen::Vector2d uv;
  double u_right = -1.0;
  double inv_sigma2 = 1.0;  // 1 / 1.2^(2 * octave)
};

struct PoseOptimizationResult {
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  std::vector<bool> inlier;  // per observation, after the last round
  int num_inliers = 0;
};

/// Robust Gauss-Newton on SE(3) with the left perturbation [omega; v] (ALGORITHMS.md §6.4):
/// reprojection residuals over the octave sigma plus, with depth, `stereo`'s disparity residual,
/// Huber with deltas sqrt(chi2), 4 rounds of inlier/outlier reclassification restarting from
/// `initial_cam_from_world`.
PoseOptimizationResult OptimizePose(const std::vector<PoseObservation>& observations,
                                    const Eigen::Isometry3d& initial_cam_from_world,
                                    const PinholeCamera& camera, const VirtualStereo& stereo,
                                    const PoseOptimizerOptions& options = {});

}  // namespace doaslam::vo
