// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::sim {

/// Throws InputError naming `what` (e.g. "source 2 trajectory") if the trajectory is empty, has a
/// non-finite time or pose, or timestamps that do not strictly increase.
void ValidateTrajectory(const Trajectory& trajectory, const std::string& what);

/// Pose at t_s: translation interpolated linearly and rotation by slerp between the neighbouring
/// samples; held constant before the first and after the last sample. Precondition: validated.
Eigen::Isometry3d PoseAt(const Trajectory& trajectory, double t_s);

}  // namespace doaslam::sim
