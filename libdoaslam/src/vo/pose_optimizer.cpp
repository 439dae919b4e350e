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

// whitened residual of an observation at pose T: the reprojection (u, v) over the octave sigma and,
// with depth, the disparity residual of VirtualStereo; its Jacobian in the left perturbation
// [omega; v] when J is given (ALGORITHMS.md §6.4). False for a point behind the camera.
bool Whitened(const PoseObservation& o, const Eigen::Isometry3d& T, const PinholeCamera& camera,
              const VirtualStereo& stereo, Eigen::Vector3d& e, Eigen::Matrix<double, 3, 6>* J) {
  const Eigen::Vector3d pc = T * o.p_in_world;
  if (pc.z() <= 1e-6) return false;
  const double iz = 1.0 / pc.z();
  const double inv_sigma = std::sqrt(o.inv_sigma2);
  const bool with_depth = o.u_right >= 0.0;
  e << (camera.fx * pc.x() * iz + camera.cx - o.uv.x()) * inv_sigma,
      (camera.fy * pc.y() * iz + camera.cy - o.uv.y()) * inv_sigma,
      with_depth ? stereo.DisparityResidual(iz, o.uv.x(), o.u_right) : 0.0;
  if (J != nullptr) {
    // d(residual)/d(p_in_cam), whitened; dp_in_cam = -[p_in_cam]x omega + v
    Eigen::Matrix3d Jp;
    Jp << camera.fx * iz * inv_sigma, 0, -camera.fx * pc.x() * iz * iz * inv_sigma,  //
        0, camera.fy * iz * inv_sigma, -camera.fy * pc.y() * iz * iz * inv_sigma,     //
        0, 0, with_depth ? -stereo.bf_px_m * iz * iz / stereo.disparity_sigma_px : 0.0;
    J->leftCols<3>() = -Jp * Skew(pc);
    J->rightCols<3>() = Jp;
  }
  return true;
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
                                    const PinholeCamera& camera, const VirtualStereo& stereo,
                                    const PoseOptimizerOptions& options) {
  options.Validate();
  stereo.Validate();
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
        Eigen::Vector3d e;
        Eigen::Matrix<double, 3, 6> J;
        if (!Whitened(o, T, camera, stereo, e, &J)) continue;
        // Huber weight on the whitened residual
        const double chi2 = e.squaredNorm();
        const double delta = o.u_right >= 0.0 ? delta_stereo : delta_mono;
        const double w = robust && chi2 > delta * delta ? delta / std::sqrt(chi2) : 1.0;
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
      const double chi2_gate = o.u_right >= 0.0 ? options.chi2_stereo : options.chi2_mono;
      Eigen::Vector3d e;
      const bool ok = Whitened(o, T, camera, stereo, e, nullptr) && e.squaredNorm() <= chi2_gate;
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
