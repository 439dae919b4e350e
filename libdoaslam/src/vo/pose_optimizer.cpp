// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Pose-only optimisation after ORB-SLAM2's Optimizer::PoseOptimization (ALGORITHMS.md §6.4).
#include "doaslam/vo/pose_optimizer.hpp"

#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam::vo {

namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

// left update T <- Exp([omega; v]) T: R <- Exp(omega) R, t <- Exp(omega) t + v (ALGORITHMS.md §6.4)
void ApplyUpdate(const Eigen::Matrix<double, 6, 1>& dx, Eigen::Isometry3d& T) {
  const Eigen::Vector3d omega = dx.head<3>();
  const double angle = omega.norm();
  const Eigen::Matrix3d dR = angle < 1e-12
                                 ? Eigen::Matrix3d::Identity()
                                 : Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = dR * T.linear();
  out.translation() = dR * T.translation() + dx.tail<3>();
  T = out;
}

}  // namespace

void PoseOptimizerOptions::Validate() const {
  constexpr const char* kOwner = "PoseOptimizerOptions";
  DOASLAM_CHECK_RANGE(kOwner, rounds, 1, 100);
  DOASLAM_CHECK_RANGE(kOwner, iterations_per_round, 1, 1000);
  DOASLAM_CHECK_OPTION(kOwner, chi2_mono, chi2_mono > 0);
  DOASLAM_CHECK_OPTION(kOwner, chi2_stereo, chi2_stereo > 0);
  DOASLAM_CHECK_OPTION(kOwner, robust_rounds, robust_rounds >= 0);
  DOASLAM_CHECK_OPTION(kOwner, min_edges, min_edges >= 3);
}

PoseOptimizationResult OptimizePose(const std::vector<PoseObservation>& observations,
                                    const Eigen::Isometry3d& initial_cam_from_world,
                                    const PinholeCamera& camera, double bf,
                                    const PoseOptimizerOptions& options) {
  options.Validate();
  const std::size_t n = observations.size();
  PoseOptimizationResult result;
  result.cam_from_world = initial_cam_from_world;
  result.inlier.assign(n, true);
  result.num_inliers = static_cast<int>(n);
  if (static_cast<int>(n) < options.min_edges) return result;

  const double delta_mono = std::sqrt(options.chi2_mono);
  const double delta_stereo = std::sqrt(options.chi2_stereo);
  for (int round = 0; round < options.rounds; ++round) {
    // each round restarts from the initial pose, as ORB-SLAM2 does
    Eigen::Isometry3d T = initial_cam_from_world;
    const bool robust = round < options.robust_rounds;
    for (int it = 0; it < options.iterations_per_round; ++it) {
      Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
      int used = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!result.inlier[i]) continue;
        const PoseObservation& o = observations[i];
        const Eigen::Vector3d pc = T * o.p_in_world;
        if (pc.z() <= 1e-6) continue;
        const double iz = 1.0 / pc.z();
        const double u = camera.fx * pc.x() * iz + camera.cx;
        const double v = camera.fy * pc.y() * iz + camera.cy;
        const bool stereo = o.u_right >= 0.0;
        Eigen::Vector3d e(u - o.uv.x(), v - o.uv.y(), stereo ? (u - bf * iz) - o.u_right : 0.0);
        Eigen::Matrix<double, 3, 3> Jp;
        Jp << camera.fx * iz, 0, -camera.fx * pc.x() * iz * iz, 0, camera.fy * iz,
            -camera.fy * pc.y() * iz * iz, camera.fx * iz, 0,
            -camera.fx * pc.x() * iz * iz + bf * iz * iz;
        Eigen::Matrix<double, 3, 6> J;
        J.leftCols<3>() = -Jp * Skew(pc);
        J.rightCols<3>() = Jp;
        if (!stereo) J.row(2).setZero();
        // Huber weight on the whitened residual
        const double chi2 = o.inv_sigma2 * e.squaredNorm();
        double w = o.inv_sigma2;
        const double delta = stereo ? delta_stereo : delta_mono;
        if (robust && chi2 > delta * delta) w *= delta / std::sqrt(chi2);
        H.noalias() += w * J.transpose() * J;
        g.noalias() += w * J.transpose() * e;
        ++used;
      }
      if (used < 3) break;
      const Eigen::Matrix<double, 6, 1> dx = H.ldlt().solve(-g);
      if (!dx.allFinite()) break;
      ApplyUpdate(dx, T);
      if (dx.squaredNorm() < 1e-14) break;
    }

    // reclassify every observation against the gates
    int inliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const PoseObservation& o = observations[i];
      const Eigen::Vector3d pc = T * o.p_in_world;
      bool ok = pc.z() > 1e-6;
      if (ok) {
        const double iz = 1.0 / pc.z();
        const double u = camera.fx * pc.x() * iz + camera.cx;
        const double v = camera.fy * pc.y() * iz + camera.cy;
        const bool stereo = o.u_right >= 0.0;
        Eigen::Vector3d e(u - o.uv.x(), v - o.uv.y(), stereo ? (u - bf * iz) - o.u_right : 0.0);
        const double chi2 = o.inv_sigma2 * e.squaredNorm();
        ok = chi2 <= (stereo ? options.chi2_stereo : options.chi2_mono);
      }
      result.inlier[i] = ok;
      inliers += ok ? 1 : 0;
    }
    result.cam_from_world = T;
    result.num_inliers = inliers;
    if (inliers < options.min_edges) break;
  }
  return result;
}

}  // namespace doaslam::vo
