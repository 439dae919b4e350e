// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Rigid 4x4 transforms in calibration.yaml and scenario files: the check and the reader.
#pragma once

#include <Eigen/Geometry>

#include "yaml_util.hpp"

namespace doaslam::dataset::detail {

/// Orthonormal rotation (|RᵀR − I| < 1e-3) with det +1 (to 1e-3) and last row 0 0 0 1 (to 1e-6).
bool IsRigid(const Eigen::Matrix4d& T);

/// Row-major 4x4 rigid transform; InputError "<where>expected a rigid 4x4 transform ..." when
/// it is not one. The rotation is re-orthonormalised.
Eigen::Isometry3d ReadRigidTransform(const YamlNode& node);

}  // namespace doaslam::dataset::detail
