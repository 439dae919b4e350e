// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam::vo {

struct PnpRansacResult {
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  std::vector<int> inliers;  // indices into the correspondences, ascending
};

/// Camera pose from 3-D/2-D correspondences without a prior: RANSAC over EPnP models on 5-point
/// samples (OpenCV solvePnPRansac), refitted on the consensus set by SQPnP (Terzakis & Lourakis,
/// ECCV 2020). The refit OpenCV does by default (SOLVEPNP_ITERATIVE: DLT start, then
/// Levenberg-Marquardt) can land on a pose that puts the points behind the camera when they lie
/// near a plane (a floor with a few centimetres of relief); SQPnP keeps them in front. Inliers are
/// the consensus correspondences in front of the refitted pose. Empty when RANSAC finds no model or
/// fewer than `min_inliers` inliers remain (or there are fewer than 5 correspondences); InputError
/// when `p_in_world` and `uv` differ in size. `uv` are undistorted pixels.
std::optional<PnpRansacResult> SolvePnpRansac(const std::vector<Eigen::Vector3d>& p_in_world,
                                              const std::vector<Eigen::Vector2d>& uv,
                                              const PinholeCamera& camera, double reprojection_px,
                                              int iterations, int min_inliers);

}  // namespace doaslam::vo
