// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <string>

#include <Eigen/Core>

namespace doaslam::eval {

/// y ≈ scale * R * x + t, the least-squares similarity of Umeyama (IEEE TPAMI 13(4), 1991).
struct Similarity {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double scale = 1.0;
  bool reliable = true;  // false when the point sets are static or collinear
  std::string warning;   // why it is not reliable
};

/// Aligns x onto y (3 x N each, N >= 3). with_scale = false gives the rigid (Kabsch/Horn) fit of
/// the TUM benchmark's evaluate_ate. Static or collinear x or y make the rotation ambiguous: the
/// result is then flagged unreliable (evo's "degenerate covariance rank").
Similarity UmeyamaAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale);

}  // namespace doaslam::eval
