// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Geometry>

namespace doaslam {

/// A rigid pose at a time: `world_from_body` maps points from the body frame into the world.
struct StampedPose {
  double t_s = 0.0;                                             // timestamp, seconds
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
};

/// Poses sorted by strictly increasing timestamp.
using Trajectory = std::vector<StampedPose>;

}  // namespace doaslam
