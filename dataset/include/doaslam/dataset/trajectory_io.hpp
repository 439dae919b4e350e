// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>

#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::dataset {

/// Reads a TUM pose list "timestamp tx ty tz qx qy qz qw" (camera-to-world, or body-to-world).
/// Throws InputError "<file>:<line>: ..." for a wrong field count, NaN/inf, a quaternion whose norm
/// differs from 1 by more than 1e-3, or timestamps that do not strictly increase. Quaternions are
/// normalised after the check.
Trajectory ReadTumTrajectory(const std::filesystem::path& file);

/// Writes a TUM pose list with exact (round-trip) numbers, atomically.
void WriteTumTrajectory(const std::filesystem::path& file, const Trajectory& trajectory);

}  // namespace doaslam::dataset
