// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/depth_noise.hpp"

#include <gtest/gtest.h>

#include "doaslam/error.hpp"

namespace doaslam::sim {
namespace {

TEST(DepthNoise, FlatWallKeepsItsMeanAndGetsKinectLikeSpread) {
  const cv::Mat wall(120, 160, CV_32FC1, cv::Scalar(2.0f));
  const cv::Mat noisy = AddDepthNoise(wall, {.seed = 3});
  cv::Scalar mean, stddev;
  cv::meanStdDev(noisy, mean, stddev, noisy > 0.0f);
  EXPECT_EQ(cv::countNonZero(noisy), 160 * 120);
  EXPECT_NEAR(mean[0], 2.0, 0.01);
  // at 2 m the disparity (18 px) is on the 1/8 px grid; the inverted-depth noise moves
  // round(35130 / 200 + n / 6 + 0.5) to a neighbouring integer for a few percent of the pixels,
  // i.e. by about 1.1 cm
  EXPECT_GT(stddev[0], 0.0005);
  EXPECT_LT(stddev[0], 0.01);
  EXPECT_GT(cv::countNonZero(cv::abs(noisy - 2.0f) > 0.005f), 160 * 120 / 100);
}

TEST(DepthNoise, DropsOutOfRangePixelsAndIsSeeded) {
  cv::Mat depth(60, 80, CV_32FC1, cv::Scalar(1.5f));
  depth.colRange(0, 20).setTo(5.0f);   // beyond 3.86 m
  depth.colRange(60, 80).setTo(0.0f);  // no measurement
  const DepthNoiseOptions options{.seed = 9};
  const cv::Mat a = AddDepthNoise(depth, options), b = AddDepthNoise(depth, options);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(a.colRange(2, 18)), 0);
  EXPECT_EQ(cv::countNonZero(a.colRange(62, 78)), 0);
  EXPECT_EQ(cv::countNonZero(a.colRange(25, 55)), 60 * 30);
  EXPECT_GT(cv::norm(a, AddDepthNoise(depth, {.seed = 10}), cv::NORM_INF), 0.0);
}

TEST(DepthNoise, RejectsBadInput) {
  EXPECT_THROW(AddDepthNoise(cv::Mat(4, 4, CV_16UC1), {}), InputError);
  EXPECT_THROW(AddDepthNoise(cv::Mat(4, 4, CV_32FC1), {.max_depth_m = 0.1}), ConfigError);
}

}  // namespace
}  // namespace doaslam::sim
