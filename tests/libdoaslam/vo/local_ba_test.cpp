// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/local_ba.hpp"

#include <cstdio>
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

  const LocalBaResult r = RunLocalBa(map, cam, {.bf_px_m = kBf}, scales);
  ASSERT_TRUE(r.ran);
  EXPECT_EQ(r.num_residuals, 300);
  EXPECT_EQ(r.num_outliers, 1);
  EXPECT_LT((map.Keyframes().back().cam_from_world.translation() - cam1.translation()).norm(),
            1e-4);
  EXPECT_EQ(map.Keyframes().back().point_of_kp[7], -1);
}

// Two keyframes 0.3 m apart see 150 points at exact pixels, with depths off by 2 mm (sigma, each
// keyframe its own draw), so the points that keyframe 0's depths made lie off too. The disparity
// residuals weigh the depths by disparity_sigma_px: at 0.05 px (2 mm at 1.5–3 m is 0.009–0.036 px
// with bf = 40 px m) the points stay near the mean of the two depths, at 5 px the exact pixels
// triangulate them.
TEST(LocalBa, TheDisparitySigmaWeighsTheDepthsAgainstTheReprojections) {
  const PinholeCamera cam;
  const std::vector<double> scales = {1.0};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> xy(-0.8, 0.8), z(1.5, 3.0);
  std::normal_distribution<double> depth_noise_m(0.0, 0.002);
  std::vector<Eigen::Vector3d> truth;
  for (int i = 0; i < 150; ++i) truth.emplace_back(xy(rng), xy(rng), z(rng));
  const auto noisy = [&](Keyframe kf) {
    for (std::size_t i = 0; i < kf.frame.Size(); ++i) {
      kf.frame.depth_m[i] += depth_noise_m(rng);
      kf.frame.u_right[i] = kf.frame.uv[i].x() - kBf / kf.frame.depth_m[i];
    }
    return kf;
  };
  Eigen::Isometry3d cam1 = Eigen::Isometry3d::Identity();
  cam1.translation() = Eigen::Vector3d(-0.3, 0.0, 0.0);
  const Keyframe kf0 = noisy(Observe(0, Eigen::Isometry3d::Identity(), truth, cam));
  const Keyframe kf1_noisy = noisy(Observe(1, cam1, truth, cam));

  const auto point_error_m = [&](double disparity_sigma_px) {
    LocalMap map(5);
    map.AddKeyframe(kf0, cam, scales, 10.0, 0);
    Keyframe kf1 = kf1_noisy;
    kf1.point_of_kp = map.Keyframes().front().point_of_kp;
    map.AddKeyframe(std::move(kf1), cam, scales, 10.0, 0);
    const LocalBaResult r = RunLocalBa(
        map, cam, {.bf_px_m = kBf, .disparity_sigma_px = disparity_sigma_px}, scales);
    EXPECT_EQ(r.num_outliers, 0);
    double sum_m = 0.0;
    const std::vector<int>& point_of_kp = map.Keyframes().front().point_of_kp;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      sum_m += (map.Points()[static_cast<std::size_t>(point_of_kp[i])].p_in_world - truth[i]).norm();
    }
    return sum_m / static_cast<double>(truth.size());
  };
  const double depth_trusted_m = point_error_m(0.05);
  const double pixels_trusted_m = point_error_m(5.0);
  std::printf("mean point error: %.2f mm trusting the depths, %.2f mm trusting the pixels\n",
              1e3 * depth_trusted_m, 1e3 * pixels_trusted_m);
  // the mean of two depths with sigma 2 mm errs by 1.4 mm (rms) along the ray
  EXPECT_GT(depth_trusted_m, 0.0006);
  EXPECT_LT(depth_trusted_m, 0.002);
  EXPECT_LT(pixels_trusted_m, 0.5 * depth_trusted_m);
}

TEST(LocalBa, OneKeyframeIsLeftAloneAndOptionsAreValidated) {
  const PinholeCamera cam;
  LocalMap map(5);
  map.AddKeyframe(Observe(0, Eigen::Isometry3d::Identity(), {{0.1, 0.2, 2.0}}, cam), cam, {1.0},
                  10.0, 0);
  EXPECT_FALSE(RunLocalBa(map, cam, {.bf_px_m = kBf}, {1.0}).ran);
  ExpectErrorContaining<ConfigError>(
      [] { LocalBaOptions{.fixed_keyframes = 0}.Validate(); },
      {"LocalBaOptions::fixed_keyframes = 0", "violated: fixed_keyframes >= 1"});
  ExpectErrorContaining<ConfigError>(
      [] { VirtualStereo{.disparity_sigma_px = 0.0}.Validate(); },
      {"VirtualStereo::disparity_sigma_px = 0", "violated: disparity_sigma_px > 0"});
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
