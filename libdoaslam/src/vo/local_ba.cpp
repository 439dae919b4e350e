// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Windowed bundle adjustment after ORB-SLAM2 Optimizer::LocalBundleAdjustment (ALGORITHMS.md §6.6),
// solved with Ceres: 5 robust iterations, outlier removal, 10 more without kernel.
#include "doaslam/vo/local_ba.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "doaslam/error.hpp"

namespace doaslam::vo {

namespace {

// whitened residual of a point in a keyframe, pose = [angle-axis, t] cam_from_world: the
// reprojection (u, v) with the keypoint's octave sigma and, with depth, the disparity residual of
// VirtualStereo (ALGORITHMS.md §6.6)
struct StereoReprojection {
  double u, v, u_right, inv_sigma;
  const PinholeCamera* cam;
  const VirtualStereo* stereo;

  template <typename T>
  bool operator()(const T* pose, const T* point, T* residual) const {
    T p[3];
    ceres::AngleAxisRotatePoint(pose, point, p);
    p[0] += pose[3];
    p[1] += pose[4];
    p[2] += pose[5];
    const T iz = T(1.0) / p[2];
    const T u_hat = T(cam->fx) * p[0] * iz + T(cam->cx);
    const T v_hat = T(cam->fy) * p[1] * iz + T(cam->cy);
    residual[0] = (u_hat - T(u)) * T(inv_sigma);
    residual[1] = (v_hat - T(v)) * T(inv_sigma);
    residual[2] = u_right >= 0.0 ? stereo->DisparityResidual(iz, u, u_right) : T(0.0);
    return true;
  }
};

struct Observation {
  std::size_t kf;  // index in the window
  int kp;
  int point;
};

std::array<double, 6> ToParams(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  return {w.x(), w.y(), w.z(), T.translation().x(), T.translation().y(), T.translation().z()};
}

Eigen::Isometry3d FromParams(const std::array<double, 6>& p) {
  const Eigen::Vector3d w(p[0], p[1], p[2]);
  const double angle = w.norm();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (angle > 1e-15) T.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[3], p[4], p[5]);
  return T;
}

}  // namespace

void LocalBaOptions::Validate() const {
  constexpr const char* kOwner = "LocalBaOptions";
  DOASLAM_CHECK_OPTION(kOwner, robust_iterations, robust_iterations >= 0);
  DOASLAM_CHECK_OPTION(kOwner, final_iterations, final_iterations >= 0);
  DOASLAM_CHECK_OPTION(kOwner, chi2_mono, chi2_mono > 0);
  DOASLAM_CHECK_OPTION(kOwner, chi2_stereo, chi2_stereo > 0);
  DOASLAM_CHECK_OPTION(kOwner, fixed_keyframes, fixed_keyframes >= 1);
}

LocalBaResult RunLocalBa(LocalMap& map, const PinholeCamera& camera, const VirtualStereo& stereo,
                         const std::vector<double>& scales, const LocalBaOptions& options) {
  options.Validate();
  stereo.Validate();
  LocalBaResult result;
  auto& kfs = map.Keyframes();
  auto& points = map.Points();
  if (kfs.size() <= static_cast<std::size_t>(options.fixed_keyframes)) return result;
  result.ran = true;

  std::vector<std::array<double, 6>> poses;
  for (const Keyframe& kf : kfs) poses.push_back(ToParams(kf.cam_from_world));
  std::vector<Observation> obs;
  for (std::size_t i = 0; i < kfs.size(); ++i) {
    for (std::size_t k = 0; k < kfs[i].point_of_kp.size(); ++k) {
      const int id = kfs[i].point_of_kp[k];
      if (id >= 0 && !points[static_cast<std::size_t>(id)].bad) {
        obs.push_back({i, static_cast<int>(k), id});
      }
    }
  }
  result.num_residuals = static_cast<int>(obs.size());

  std::vector<bool> inlier(obs.size(), true);
  const auto solve = [&](bool robust, int iterations) {
    if (iterations == 0) return;
    ceres::Problem problem;
    for (std::size_t j = 0; j < obs.size(); ++j) {
      if (!inlier[j]) continue;
      const Observation& o = obs[j];
      const Frame& f = kfs[o.kf].frame;
      const auto k = static_cast<std::size_t>(o.kp);
      const bool with_depth = f.u_right[k] >= 0.0;
      auto* cost = new ceres::AutoDiffCostFunction<StereoReprojection, 3, 6, 3>(
          new StereoReprojection{f.uv[k].x(), f.uv[k].y(), f.u_right[k],
                                 1.0 / scales[static_cast<std::size_t>(f.octave[k])], &camera,
                                 &stereo});
      const double chi2_gate = with_depth ? options.chi2_stereo : options.chi2_mono;
      ceres::LossFunction* loss = robust ? new ceres::HuberLoss(std::sqrt(chi2_gate)) : nullptr;
      problem.AddResidualBlock(cost, loss, poses[o.kf].data(),
                               points[static_cast<std::size_t>(o.point)].p_in_world.data());
    }
    for (std::size_t i = 0; i < kfs.size(); ++i) {
      if (problem.HasParameterBlock(poses[i].data()) &&
          i < static_cast<std::size_t>(options.fixed_keyframes)) {
        problem.SetParameterBlockConstant(poses[i].data());
      }
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_SCHUR;
    solver.max_num_iterations = iterations;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
  };

  // robust stage, then drop observations beyond the gates or behind the camera (ALGORITHMS.md §6.6)
  solve(true, options.robust_iterations);
  for (std::size_t j = 0; j < obs.size(); ++j) {
    const Observation& o = obs[j];
    const Frame& f = kfs[o.kf].frame;
    const auto k = static_cast<std::size_t>(o.kp);
    const StereoReprojection r{f.uv[k].x(), f.uv[k].y(), f.u_right[k],
                               1.0 / scales[static_cast<std::size_t>(f.octave[k])], &camera,
                               &stereo};
    const Eigen::Isometry3d T = FromParams(poses[o.kf]);
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(o.point)].p_in_world;
    double e[3];
    r(poses[o.kf].data(), p.data(), e);
    const bool with_depth = f.u_right[k] >= 0.0;
    const double chi2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    if ((T * p).z() <= 0.0 || chi2 > (with_depth ? options.chi2_stereo : options.chi2_mono)) {
      inlier[j] = false;
      ++result.num_outliers;
    }
  }
  solve(false, options.final_iterations);

  // write back poses; outliers leave their keyframe and point
  for (std::size_t i = 0; i < kfs.size(); ++i) kfs[i].cam_from_world = FromParams(poses[i]);
  for (std::size_t j = 0; j < obs.size(); ++j) {
    if (inlier[j]) continue;
    const Observation& o = obs[j];
    kfs[o.kf].point_of_kp[static_cast<std::size_t>(o.kp)] = -1;
    auto& list = points[static_cast<std::size_t>(o.point)].observations;
    const int kf_id = kfs[o.kf].id;
    std::erase_if(list, [&](const auto& ob) { return ob.first == kf_id && ob.second == o.kp; });
    if (list.empty()) points[static_cast<std::size_t>(o.point)].bad = true;
  }
  for (int id : map.LocalPointIds()) map.UpdatePointStats(id, scales);
  return result;
}

}  // namespace doaslam::vo
