// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/pose_optimizer.hpp"

#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::vo {
namespace {

using doaslam::testing::ExpectErrorContaining;

constexpr double kBf = 40.0;

Eigen::Isometry3d MakePose(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// points in front of the camera observed exactly at `cam_from_world`, some with depth
std::vector<PoseObservation> Observe(const Eigen::Isometry3d& cam_from_world,
                                     const PinholeCamera& cam, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-1.5, 1.5);
  std::uniform_real_distribution<double> z(1.0, 4.0);
  std::vector<PoseObservation> obs;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d pc(xy(rng), xy(rng), z(rng));
    PoseObservation o;
    o.p_in_world = cam_from_world.inverse() * pc;
    o.uv = cam.Project(pc);
    o.u_right = i % 4 == 0 ? -1.0 : o.uv.x() - kBf / pc.z();
    obs.push_back(o);
  }
  return obs;
}

TEST(PoseOptimizer, RecoversPoseFromPerturbedStartWithOutliers) {
  std::mt19937 rng(7);
  const PinholeCamera cam;
  const Eigen::Isometry3d truth = MakePose({0.1, -0.2, 0.05}, {0.3, -0.1, 0.2});
  auto obs = Observe(truth, cam, 300, rng);
  // a fifth of the matches are wrong by tens of pixels
  for (std::size_t i = 0; i < obs.size(); i += 5) obs[i].uv += Eigen::Vector2d(40.0, -25.0);
  const Eigen::Isometry3d start = MakePose({0.12, -0.17, 0.06}, {0.33, -0.12, 0.17});
  const PoseOptimizationResult r = OptimizePose(obs, start, cam, {.bf_px_m = kBf});
  EXPECT_LT((r.cam_from_world.translation() - truth.translation()).norm(), 1e-6);
  EXPECT_LT((r.cam_from_world.linear() - truth.linear()).norm(), 1e-6);
  EXPECT_EQ(r.num_inliers, 240);
  for (std::size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(r.inlier[i], i % 5 != 0) << i;
}

TEST(PoseOptimizer, ConvergesAlongTheTranslationYawCoupling) {
  std::mt19937 rng(11);
  const PinholeCamera cam;
  const Eigen::Isometry3d truth = MakePose({0.0, 0.0, 0.001}, {-0.25, -0.15, -0.25});
  const auto obs = Observe(truth, cam, 300, rng);
  for (double dx : {0.01, 0.03, 0.06}) {
    const Eigen::Isometry3d start = MakePose({0.0, dx / 2.0, 0.001}, {-0.25 + dx, -0.15, -0.25});
    const PoseOptimizationResult r = OptimizePose(obs, start, cam, {.bf_px_m = kBf});
    EXPECT_LT((r.cam_from_world.translation() - truth.translation()).norm(), 1e-6) << dx;
    EXPECT_EQ(r.num_inliers, 300);
  }
}

// The disparity residual (bf/z - (u - u_R)) / sigma_d weighs the depths against the pixels: with
// pixel noise of 1 px and exact depths a small sigma_d finds the pose better than a large one, and
// with exact pixels and depths 1 % off the other way round. u_R is made from the measured u, as
// MakeFrame does, so u - u_R is bf/depth however noisy u is.
TEST(PoseOptimizer, TheDisparitySigmaWeighsTheDepthsAgainstThePixels) {
  const PinholeCamera cam;
  const Eigen::Isometry3d truth = MakePose({0.05, -0.1, 0.02}, {0.2, -0.1, 0.3});
  const Eigen::Isometry3d start = MakePose({0.06, -0.09, 0.02}, {0.22, -0.12, 0.33});
  const auto pose_error_m = [&](double pixel_sigma_px, double depth_sigma_rel,
                                double disparity_sigma_px) {
    std::mt19937 rng(5);
    std::normal_distribution<double> pixel_noise(0.0, pixel_sigma_px);
    std::normal_distribution<double> depth_noise(0.0, depth_sigma_rel);
    auto obs = Observe(truth, cam, 300, rng);
    for (PoseObservation& o : obs) {
      const double depth_m = (truth * o.p_in_world).z() * (1.0 + depth_noise(rng));
      o.uv += Eigen::Vector2d(pixel_noise(rng), pixel_noise(rng));
      o.u_right = o.uv.x() - kBf / depth_m;
    }
    const PoseOptimizationResult r = OptimizePose(
        obs, start, cam, {.bf_px_m = kBf, .disparity_sigma_px = disparity_sigma_px},
        {.robust_rounds = 0});
    return (r.cam_from_world.inverse().translation() - truth.inverse().translation()).norm();
  };
  const double noisy_pixels_trust_depths_m = pose_error_m(1.0, 0.0, 0.02);
  const double noisy_pixels_trust_pixels_m = pose_error_m(1.0, 0.0, 5.0);
  const double noisy_depths_trust_depths_m = pose_error_m(0.0, 0.01, 0.02);
  const double noisy_depths_trust_pixels_m = pose_error_m(0.0, 0.01, 5.0);
  std::printf("camera centre error (mm): noisy pixels %.3f / %.3f, noisy depths %.3f / %.3f "
              "(sigma_d 0.02 / 5 px)\n",
              1e3 * noisy_pixels_trust_depths_m, 1e3 * noisy_pixels_trust_pixels_m,
              1e3 * noisy_depths_trust_depths_m, 1e3 * noisy_depths_trust_pixels_m);
  EXPECT_LT(noisy_pixels_trust_depths_m, 0.5 * noisy_pixels_trust_pixels_m);
  EXPECT_LT(noisy_depths_trust_pixels_m, 0.5 * noisy_depths_trust_depths_m);
}

TEST(PoseOptimizer, TooFewObservationsReturnTheInitialPose) {
  std::mt19937 rng(3);
  const PinholeCamera cam;
  const auto obs = Observe(Eigen::Isometry3d::Identity(), cam, 5, rng);
  const Eigen::Isometry3d start = MakePose({0.0, 0.1, 0.0}, {0.1, 0.0, 0.0});
  const PoseOptimizationResult r = OptimizePose(obs, start, cam, {.bf_px_m = kBf});
  EXPECT_TRUE(r.cam_from_world.isApprox(start));
}

TEST(PoseOptimizer, InvalidOptionsNameTheField) {
  ExpectErrorContaining<ConfigError>([] { PoseOptimizerOptions{.rounds = 0}.Validate(); },
                                     {"PoseOptimizerOptions::rounds = 0",
                                      "violated: 1 <= rounds <= 100"});
}

}  // namespace
}  // namespace doaslam::vo
