// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/depth_noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

// At 2 m the disparity f·b/z = 36 / 2 = 18 px lies on the 1/8 px grid and the pixel shifts only
// resample a constant image, so every pixel becomes 35130 / k / 100 m with
// k = round(35130 / 200 + 0.5 + s·n), n ~ N(0, 1), s = inverse_depth_std = 1/6: k = 176 (1.99602 m)
// unless s·n >= 0.35 (k = 177, 1.98475 m, p = 1.8 %) or s·n < -0.65 (k = 175, p = 5e-5): mean
// 1.99582 m, std 1.50 mm. Mean, std and moved fraction are checked against this model within 4
// standard errors of the 19200-pixel sample (independent n per pixel), so the checks hold for all
// but about 1 in 5000 seeds rather than for the one chosen.
TEST(DepthNoise, FlatWallFollowsTheQuantisedInverseDepthModel) {
  const DepthNoiseOptions o{.seed = 3};
  const cv::Mat noisy = AddDepthNoise(cv::Mat(120, 160, CV_32FC1, cv::Scalar(2.0f)), o);
  ASSERT_EQ(cv::countNonZero(noisy), 160 * 120);
  const double num_px = 160.0 * 120.0;

  // the model's three levels and their probabilities
  const auto depth_m = [](double k) { return 35130.0 / k / 100.0; };
  const auto upper_tail = [](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); };
  const double centre = 35130.0 / 200.0 + 0.5;
  const double p_near = upper_tail((176.5 - centre) / o.inverse_depth_std);
  const double p_far = upper_tail((centre - 175.5) / o.inverse_depth_std);
  const double z = depth_m(176.0), dz_near = depth_m(177.0) - z, dz_far = depth_m(175.0) - z;
  const double offset = p_near * dz_near + p_far * dz_far;
  const double variance = p_near * dz_near * dz_near + p_far * dz_far * dz_far - offset * offset;
  const double p_moved = p_near + p_far;

  cv::Scalar mean, stddev;
  cv::meanStdDev(noisy, mean, stddev);
  EXPECT_NEAR(mean[0], z + offset, 4.0 * std::sqrt(variance / num_px));
  // nearly two levels |dz| apart: std = |dz|·sqrt(p(1 − p)), whose standard error by the delta
  // method is |dz|·(1 − 2p) / (2·sqrt(N))
  EXPECT_NEAR(stddev[0], std::sqrt(variance),
              4.0 * std::abs(dz_near) * (1.0 - 2.0 * p_near) / (2.0 * std::sqrt(num_px)));
  // neighbouring levels are more than 1 cm apart
  const double moved = cv::countNonZero(cv::abs(noisy - z) > 0.005) / num_px;
  EXPECT_NEAR(moved, p_moved, 4.0 * std::sqrt(p_moved * (1.0 - p_moved) / num_px));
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
  ExpectErrorContaining<InputError>([] { AddDepthNoise(cv::Mat(4, 4, CV_16UC1), {}); },
                                    {"AddDepthNoise", "expected a CV_32FC1 image"});
  ExpectErrorContaining<ConfigError>(
      [] { AddDepthNoise(cv::Mat(4, 4, CV_32FC1), {.max_depth_m = 0.1}); },
      {"DepthNoiseOptions::max_depth_m = 0.1", "violated: max_depth_m > min_depth_m"});
}

}  // namespace
}  // namespace doaslam::sim
