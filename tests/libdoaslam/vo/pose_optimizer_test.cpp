// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/pose_optimizer.hpp"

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
  const PoseOptimizationResult r = OptimizePose(obs, start, cam, kBf);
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
    const PoseOptimizationResult r = OptimizePose(obs, start, cam, kBf);
    EXPECT_LT((r.cam_from_world.translation() - truth.translation()).norm(), 1e-6) << dx;
    EXPECT_EQ(r.num_inliers, 300);
  }
}

TEST(PoseOptimizer, TooFewObservationsReturnTheInitialPose) {
  std::mt19937 rng(3);
  const PinholeCamera cam;
  const auto obs = Observe(Eigen::Isometry3d::Identity(), cam, 5, rng);
  const Eigen::Isometry3d start = MakePose({0.0, 0.1, 0.0}, {0.1, 0.0, 0.0});
  const PoseOptimizationResult r = OptimizePose(obs, start, cam, kBf);
  EXPECT_TRUE(r.cam_from_world.isApprox(start));
}

TEST(PoseOptimizer, InvalidOptionsNameTheField) {
  ExpectErrorContaining<ConfigError>([] { PoseOptimizerOptions{.rounds = 0}.Validate(); },
                                     {"PoseOptimizerOptions::rounds = 0",
                                      "violated: 1 <= rounds <= 100"});
}

}  // namespace
}  // namespace doaslam::vo
