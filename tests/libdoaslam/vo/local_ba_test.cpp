// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/local_ba.hpp"

#include <random>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"
#include "support/expect_error.hpp"

namespace doaslam::vo {
namespace {

using doaslam::testing::ExpectErrorContaining;

constexpr double kBf = 40.0;

// keyframe observing `points` exactly from `cam_from_world`, every keypoint at level 0
Keyframe Observe(int id, const Eigen::Isometry3d& cam_from_world,
                 const std::vector<Eigen::Vector3d>& points, const PinholeCamera& cam) {
  Keyframe kf;
  kf.id = id;
  kf.cam_from_world = cam_from_world;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d pc = cam_from_world * points[i];
    const Eigen::Vector2d uv = cam.Project(pc);
    kf.frame.keypoints.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()), 31.f);
    kf.frame.uv.push_back(uv);
    kf.frame.depth_m.push_back(pc.z());
    kf.frame.u_right.push_back(uv.x() - kBf / pc.z());
    kf.frame.descriptors.push_back({});
    kf.frame.octave.push_back(0);
    kf.frame.in_mask.push_back(false);
  }
  return kf;
}

TEST(LocalBa, PullsAPerturbedKeyframeBackAndDropsAnOutlier) {
  const PinholeCamera cam;
  const std::vector<double> scales = {1.0, 1.2};
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> xy(-1.0, 1.0), z(1.5, 3.0);
  std::vector<Eigen::Vector3d> truth;
  for (int i = 0; i < 150; ++i) truth.emplace_back(xy(rng), xy(rng), z(rng));

  // the first keyframe creates the points from depth, the second observes them all
  LocalMap map(5);
  map.AddKeyframe(Observe(0, Eigen::Isometry3d::Identity(), truth, cam), cam, scales, 10.0, 0);
  Eigen::Isometry3d cam1 = Eigen::Isometry3d::Identity();
  cam1.translation() = Eigen::Vector3d(-0.1, 0.02, 0.0);
  Keyframe kf1 = Observe(1, cam1, truth, cam);
  kf1.point_of_kp = map.Keyframes().front().point_of_kp;
  kf1.frame.uv[7] += Eigen::Vector2d(25.0, -15.0);  // one wrong observation
  kf1.cam_from_world.translation() += Eigen::Vector3d(0.01, -0.005, 0.008);
  map.AddKeyframe(std::move(kf1), cam, scales, 10.0, 0);

  const LocalBaResult r = RunLocalBa(map, cam, kBf, scales);
  ASSERT_TRUE(r.ran);
  EXPECT_EQ(r.num_residuals, 300);
  EXPECT_EQ(r.num_outliers, 1);
  EXPECT_LT((map.Keyframes().back().cam_from_world.translation() - cam1.translation()).norm(),
            1e-4);
  EXPECT_EQ(map.Keyframes().back().point_of_kp[7], -1);
}

TEST(LocalBa, OneKeyframeIsLeftAloneAndOptionsAreValidated) {
  const PinholeCamera cam;
  LocalMap map(5);
  map.AddKeyframe(Observe(0, Eigen::Isometry3d::Identity(), {{0.1, 0.2, 2.0}}, cam), cam, {1.0},
                  10.0, 0);
  EXPECT_FALSE(RunLocalBa(map, cam, kBf, {1.0}).ran);
  ExpectErrorContaining<ConfigError>(
      [] { LocalBaOptions{.fixed_keyframes = 0}.Validate(); },
      {"LocalBaOptions::fixed_keyframes = 0", "violated: fixed_keyframes >= 1"});
  // with local BA on, a window of no more keyframes than are held fixed would never refine one
  RgbdOdometryOptions odometry{.local_ba = true, .keyframe_window = 1};
  ExpectErrorContaining<ConfigError>(
      [&] { odometry.Validate(); },
      {"RgbdOdometryOptions::ba.fixed_keyframes = 1",
       "violated: !local_ba || ba.fixed_keyframes < keyframe_window"});
  odometry.local_ba = false;
  odometry.Validate();  // the window alone is valid without BA
}

}  // namespace
}  // namespace doaslam::vo
