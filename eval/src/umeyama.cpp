// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Umeyama, "Least-squares estimation of transformation parameters between two point patterns",
// IEEE TPAMI 13(4), 1991; equation numbers refer to that paper.
#include "doaslam/eval/umeyama.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "doaslam/error.hpp"

namespace doaslam::eval {

namespace {
constexpr double kRankTolerance = 1e-9;  // singular values below this (m^2) count as zero

int Rank(const Eigen::Matrix3Xd& centred) {
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(centred * centred.transpose() /
                                                               static_cast<double>(centred.cols()))
                                 .singularValues();
  return static_cast<int>((sv.array() > kRankTolerance).count());
}
}  // namespace

Similarity UmeyamaAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale) {
  if (x.cols() != y.cols()) throw InputError("alignment needs the same number of points in both sets");
  if (x.cols() < 3) {
    throw InputError("alignment needs at least 3 matched pairs, got " + std::to_string(x.cols()));
  }
  const double n = static_cast<double>(x.cols());
  const Eigen::Vector3d mu_x = x.rowwise().mean();  // Eq. (34)
  const Eigen::Vector3d mu_y = y.rowwise().mean();  // Eq. (35)
  const Eigen::Matrix3Xd xc = x.colwise() - mu_x;
  const Eigen::Matrix3Xd yc = y.colwise() - mu_y;
  const double sigma_x2 = xc.squaredNorm() / n;     // Eq. (36)
  const Eigen::Matrix3d cov = yc * xc.transpose() / n;  // Eq. (38)

  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;  // Eq. (43)

  Similarity sim;
  sim.R = svd.matrixU() * S * svd.matrixV().transpose();  // Eq. (40)
  if (with_scale) {
    if (sigma_x2 < kRankTolerance) throw InputError("Sim(3) alignment of a static trajectory: scale undefined");
    sim.scale = (svd.singularValues().asDiagonal() * S).trace() / sigma_x2;  // Eq. (42)
  }
  sim.t = mu_y - sim.scale * sim.R * mu_x;  // Eq. (41)

  const int rank = std::min(Rank(xc), Rank(yc));
  if (rank < 2) {
    sim.reliable = false;
    sim.warning = rank == 0 ? "the trajectory is static: rotation undetermined"
                            : "the trajectory is collinear: rotation about its line undetermined";
  }
  return sim;
}

}  // namespace doaslam::eval
