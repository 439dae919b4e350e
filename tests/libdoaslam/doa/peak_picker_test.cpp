// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/peak_picker.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/doa/candidate_grid.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

constexpr double kDeg = std::numbers::pi / 180.0;

// theta_i = -175 deg + 5 deg * i; far-field arrival times lead at the mic facing the source.
TEST(CandidateGrid, DefaultGridAndFarFieldDelays) {
  const CandidateGrid grid = MakeCandidateGrid(AzureKinectArray(), {});
  ASSERT_EQ(grid.NumAzimuths(), 72);
  EXPECT_NEAR(grid.azimuth_rad[0], -175.0 * kDeg, 1e-12);
  EXPECT_NEAR(grid.azimuth_rad[71], 180.0 * kDeg, 1e-12);
  // mic 1 sits at +y (azimuth 90 deg): a source at 90 deg reaches it 40 mm / c before the centre
  const int left = grid.NearestIndex(90.0 * kDeg);
  EXPECT_NEAR(grid.azimuth_rad[left], 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(grid.arrival_s(1, left), -0.040 / 343.0, 1e-12);
  EXPECT_NEAR(grid.arrival_s(0, left), 0.0, 1e-15);
  EXPECT_NEAR(grid.arrival_s(4, left), 0.040 / 343.0, 1e-12);
  EXPECT_EQ(grid.NearestIndex(-179.0 * kDeg), 71);  // wraps to 180 deg
  EXPECT_NEAR(WrapAngle_rad(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle_rad(-std::numbers::pi), std::numbers::pi, 1e-12);
}

TEST(PickPeaks, CircularMaximaAboveThresholdStrongestFirst) {
  const CandidateGrid grid = MakeCandidateGrid(AzureKinectArray(), {});
  Eigen::VectorXf w = Eigen::VectorXf::Constant(72, 0.01f);
  w[71] = 0.30f;  // 180 deg, a maximum across the wrap
  w[0] = 0.20f;
  w[10] = 0.05f;  // above 0.04
  w[20] = 0.03f;  // local maximum below the threshold
  w[40] = 0.10f;
  w[41] = 0.10f;  // plateau: not strict, no peak
  std::vector<DoaPeak> peaks;
  PickPeaks(w, grid, {.refine = false}, peaks);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].azimuth_rad, std::numbers::pi, 1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(peaks[0].weight), 0.30f);
  EXPECT_NEAR(peaks[1].azimuth_rad, grid.azimuth_rad[10], 1e-12);
}

// Quadratic interpolation puts a peak sampled from a parabola at its vertex, across the wrap at
// +-180 deg too, and leaves a symmetric peak on its candidate.
TEST(PickPeaks, RefinedPeakIsTheVertexOfTheParabolaThroughItsNeighbours) {
  const CandidateGrid grid = MakeCandidateGrid(AzureKinectArray(), {});
  const auto parabola = [&](double vertex_deg, double height) {
    Eigen::VectorXf w = Eigen::VectorXf::Constant(72, 0.001f);
    for (int i = 0; i < 72; ++i) {
      const double d_deg = WrapAngle_rad(grid.azimuth_rad[i] - vertex_deg * kDeg) / kDeg;
      if (std::abs(d_deg) < 8.0) w[i] = static_cast<float>(height * (1.0 - d_deg * d_deg / 100.0));
    }
    return w;
  };
  Eigen::VectorXf w = parabola(37.0, 0.2);
  w += parabola(-178.0, 0.1) - Eigen::VectorXf::Constant(72, 0.001f);  // vertex 2 deg past +-180
  std::vector<DoaPeak> peaks;
  PickPeaks(w, grid, {}, peaks);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].azimuth_rad / kDeg, 37.0, 1e-4);
  EXPECT_NEAR(peaks[0].weight, 0.2 * (1.0 - 4.0 / 100.0), 1e-6);  // the sample at 35 deg
  EXPECT_NEAR(peaks[1].azimuth_rad / kDeg, -178.0, 1e-4);
  PickPeaks(parabola(-40.0, 0.2), grid, {}, peaks);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].azimuth_rad / kDeg, -40.0, 1e-9);
}

// With more maxima than max_peaks the threshold becomes the next one's value (ALGORITHMS.md §3.6).
TEST(PickPeaks, MaxPeaksRaisesThreshold) {
  const CandidateGrid grid = MakeCandidateGrid(AzureKinectArray(), {});
  Eigen::VectorXf w = Eigen::VectorXf::Constant(72, 0.0f);
  for (int k = 0; k < 7; ++k) w[5 + 10 * k] = 0.05f + 0.01f * static_cast<float>(k);
  w[65] = w[55];  // maxima 0.05 .. 0.09 and two of 0.10
  std::vector<DoaPeak> peaks;
  peaks.reserve(6);
  const auto* data = peaks.data();
  PickPeaks(w, grid, {.min_weight = 0.04, .max_peaks = 3}, peaks);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks.data(), data);  // no reallocation
  EXPECT_FLOAT_EQ(static_cast<float>(peaks[0].weight), 0.10f);
  EXPECT_FLOAT_EQ(static_cast<float>(peaks[2].weight), 0.09f);
  PickPeaks(w, grid, {.min_weight = 0.04, .max_peaks = 6}, peaks);
  EXPECT_EQ(peaks.size(), 6u);
  // a tie with the (max_peaks + 1)-th maximum is not strictly above it: both go
  PickPeaks(w, grid, {.min_weight = 0.04, .max_peaks = 1}, peaks);
  EXPECT_TRUE(peaks.empty());
  ExpectErrorContaining<ConfigError>([] { PeakOptions{.max_peaks = 0}.Validate(); },
                                     {"PeakOptions::max_peaks = 0",
                                      "violated: 1 <= max_peaks <= 1000"});
}

}  // namespace
}  // namespace doaslam
