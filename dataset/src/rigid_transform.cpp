// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "rigid_transform.hpp"

#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam::dataset::detail {

bool IsRigid(const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  return T.allFinite() &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-3 &&
         std::abs(R.determinant() - 1.0) <= 1e-3 &&
         (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() <= 1e-6;
}

Eigen::Isometry3d ReadRigidTransform(const YamlNode& node) {
  const auto m = node.Doubles(16);
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) T(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  }
  if (!IsRigid(T)) {
    throw InputError(node.Where() +
                     "expected a rigid 4x4 transform (orthonormal rotation with det +1, last row "
                     "0 0 0 1)");
  }
  Eigen::Isometry3d rigid = Eigen::Isometry3d::Identity();
  rigid.linear() = Eigen::Quaterniond(T.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  rigid.translation() = T.topRightCorner<3, 1>();
  return rigid;
}

}  // namespace doaslam::dataset::detail
