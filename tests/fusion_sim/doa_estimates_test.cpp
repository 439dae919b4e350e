// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// A run's DOA peaks as doa.txt lines and back (apps/src/method_runner.cpp).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/dataset/doa_estimates.hpp"
#include "method_runner.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::apps {
namespace {

// A peak just above -pi is -179.99999999999997 deg: written to one decimal it would read -180.0,
// which ReadDoaEstimates refuses (azimuths lie in (-180, 180]); exact numbers read back.
TEST(DoaEstimates, PeaksReadBackAsTheyWereWritten) {
  const double just_above_minus_pi = std::nextafter(-std::numbers::pi, 0.0);
  DoaFrame frame{.t_s = 0.5};
  frame.peaks = {{.azimuth_rad = std::numbers::pi / 6, .weight = 0.25}, {.azimuth_rad = just_above_minus_pi, .weight = 0.125}};
  std::vector<dataset::DoaEstimate> estimates;
  AppendDoaEstimates(frame, 10.5, estimates);
  ASSERT_EQ(estimates.size(), 2u);
  EXPECT_DOUBLE_EQ(estimates[0].azimuth_deg, 30.0);
  EXPECT_EQ(estimates[0].t_s, 10.5);
  EXPECT_GT(estimates[1].azimuth_deg, -180.0);
  EXPECT_NEAR(estimates[1].azimuth_deg, -180.0, 1e-12);

  testing::TempDir dir;
  const auto file = dir.Path() / "doa.txt";
  dataset::WriteDoaEstimates(file, estimates);
  const auto frames = DoaFramesFromEstimates(dataset::ReadDoaEstimates(file));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].t_s, 10.5);
  ASSERT_EQ(frames[0].peaks.size(), 2u);
  EXPECT_NEAR(frames[0].peaks[0].azimuth_rad, std::numbers::pi / 6, 1e-15);
  EXPECT_EQ(frames[0].peaks[1].weight, 0.125);
  EXPECT_NEAR(frames[0].peaks[1].azimuth_rad, just_above_minus_pi, 1e-15);
}

}  // namespace
}  // namespace doaslam::apps
