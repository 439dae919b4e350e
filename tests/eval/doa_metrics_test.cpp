// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/doa_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "doaslam/eval/assignment.hpp"

namespace doaslam::eval {
namespace {

using dataset::DoaEstimate;
using doaslam::testing::ExpectErrorContaining;
using dataset::DoaLabel;

DoaLabel Truth(double t_s, int id, double az_deg) { return {t_s, id, az_deg, 0.0, 2.0}; }

TEST(AzimuthDistance, WrapsAroundPlusMinus180) {
  EXPECT_DOUBLE_EQ(AzimuthDistanceDeg(179.0, -179.0), 2.0);
  EXPECT_DOUBLE_EQ(AzimuthDistanceDeg(-170.0, 170.0), 20.0);
  EXPECT_DOUBLE_EQ(AzimuthDistanceDeg(10.0, 370.0), 0.0);
  EXPECT_DOUBLE_EQ(AzimuthDistanceDeg(0.0, 180.0), 180.0);
}

// Brute force over all permutations of the padded square matrix.
double BruteForceCost(const Eigen::MatrixXd& cost) {
  const auto n = std::max(cost.rows(), cost.cols());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a.topLeftCorner(cost.rows(), cost.cols()) = cost;
  std::vector<int> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) s += a(i, perm[static_cast<std::size_t>(i)]);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(MinCostAssignment, MatchesBruteForceOnRandomRectangularMatrices) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 6, cols = 1 + (trial / 6) % 6;
    Eigen::MatrixXd cost(rows, cols);
    for (Eigen::Index k = 0; k < cost.size(); ++k) cost.data()[k] = u(rng);
    const auto assignment = MinCostAssignment(cost);
    double total = 0.0;
    std::vector<int> used;
    int assigned = 0;
    for (int i = 0; i < rows; ++i) {
      const int j = assignment[static_cast<std::size_t>(i)];
      if (j < 0) continue;
      ++assigned;
      EXPECT_EQ(std::count(used.begin(), used.end(), j), 0) << "column used twice";
      used.push_back(j);
      total += cost(i, j);
    }
    EXPECT_EQ(assigned, std::min(rows, cols));
    EXPECT_NEAR(total, BruteForceCost(cost), 1e-9) << rows << "x" << cols;
  }
}

TEST(DoaMetrics, MissFalseAlarmAndWrapAround) {
  // frame 0: source at 179 found at -179 (2 deg across the wrap);
  // frame 1: source missed, a false alarm 90 deg away;
  // frame 2: no source active, one estimate (a false alarm)
  const std::vector<DoaLabel> gt{Truth(0.008, 1, 179.0), Truth(0.016, 1, 179.0)};
  const std::vector<DoaEstimate> est{{0.008, -179.0, 0.9}, {0.016, 89.0, 0.5}, {0.024, 10.0, 0.4}};
  const DoaMetrics m = ComputeDoaMetrics(gt, est);
  EXPECT_EQ(m.frames, 3u);
  EXPECT_EQ(m.truths, 2u);
  EXPECT_EQ(m.estimates, 3u);
  EXPECT_EQ(m.matched, 1u);
  EXPECT_DOUBLE_EQ(m.mae_deg, 2.0);
  EXPECT_DOUBLE_EQ(m.miss_rate, 0.5);
  EXPECT_DOUBLE_EQ(m.false_alarm_rate, 1.0);           // 2 false alarms per 2 truths
  EXPECT_NEAR(m.false_alarms_per_s, 2.0 / 0.024, 1e-9);  // span 0.016 s + one 8 ms frame
  EXPECT_NEAR(m.precision, 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.detection_probability.at(1), 0.5);
  // the frame without an active source adds no ground-truth direction
  ASSERT_EQ(m.truth_matches.size(), 2u);
  EXPECT_EQ(m.truth_matches[0].estimate_deg, -179.0);
  EXPECT_FALSE(m.truth_matches[1].estimate_deg.has_value());
  // OSPA p = 1, c = 30: frame 0 -> 2, frame 1 -> min(30, 90) = 30, frame 2 -> c = 30
  EXPECT_NEAR(m.ospa1_deg, (2.0 + 30.0 + 30.0) / 3.0, 1e-9);
}

// The frame interval is a step between frames, not the span over the number of frames: a
// source active only at 0 and 10 s, heard by a localiser reporting one false peak in each of the
// 1251 frames of 8 ms, covers 10.008 s (125 false alarms a second), not 20 s.
TEST(DoaMetrics, GapsInTheGroundTruthDoNotStretchTheFrameInterval) {
  const std::vector<DoaLabel> gt{Truth(0.0, 1, 0.0), Truth(10.0, 1, 0.0)};
  std::vector<DoaEstimate> est;
  for (int k = 0; k <= 1250; ++k) est.push_back({k * 0.008, 90.0, 0.5});
  const DoaMetrics m = ComputeDoaMetrics(gt, est);
  EXPECT_EQ(m.estimates, 1251u);
  EXPECT_EQ(m.matched, 0u);
  EXPECT_NEAR(m.duration_s, 10.008, 1e-9);
  EXPECT_NEAR(m.false_alarms_per_s, 1251.0 / 10.008, 1e-6);
}

TEST(DoaMetrics, TwoEstimatesCompetingForOneSource) {
  // both estimates are within the gate of source 1; only the nearer one matches it, and the
  // other, although close to source 1, is a false alarm because source 2 is 50 deg away
  const std::vector<DoaLabel> gt{Truth(1.0, 1, 10.0), Truth(1.0, 2, 70.0)};
  const std::vector<DoaEstimate> est{{1.0, 12.0, 0.5}, {1.0, 20.0, 0.4}};
  const DoaMetrics m = ComputeDoaMetrics(gt, est, {.gate_deg = 30.0});
  EXPECT_EQ(m.matched, 1u);
  EXPECT_DOUBLE_EQ(m.mae_deg, 2.0);
  EXPECT_DOUBLE_EQ(m.detection_probability.at(1), 1.0);
  EXPECT_DOUBLE_EQ(m.detection_probability.at(2), 0.0);
  ASSERT_EQ(m.truth_matches.size(), 2u);
  EXPECT_EQ(m.truth_matches[0].truth, gt[0]);
  EXPECT_EQ(m.truth_matches[0].estimate_deg, 12.0);
  EXPECT_EQ(m.truth_matches[1].truth, gt[1]);
  EXPECT_FALSE(m.truth_matches[1].estimate_deg.has_value());
  // with a 60 deg gate the optimal assignment gives 20 -> 70 (50 deg) to match both sources,
  // where nearest-first (12 -> 10, then 20 -> 10 taken) would match one
  const DoaMetrics wide = ComputeDoaMetrics(gt, est, {.gate_deg = 60.0});
  EXPECT_EQ(wide.matched, 2u);
  EXPECT_DOUBLE_EQ(wide.mae_deg, (2.0 + 50.0) / 2.0);
  EXPECT_EQ(wide.truth_matches[1].estimate_deg, 20.0);
  // OSPA p = 2 with c = 30: sqrt((2^2 + 30^2) / 2)
  EXPECT_NEAR(m.ospa2_deg, std::sqrt((4.0 + 900.0) / 2.0), 1e-9);
}

TEST(DoaMetrics, GateIsInclusiveAndFramesPairByTime) {
  const std::vector<DoaLabel> gt{Truth(2.0, 1, 0.0)};
  EXPECT_EQ(ComputeDoaMetrics(gt, {{2.003, 15.0, 1.0}}, {.gate_deg = 15.0}).matched, 1u);
  EXPECT_EQ(ComputeDoaMetrics(gt, {{2.003, 15.5, 1.0}}, {.gate_deg = 15.0}).matched, 0u);
  // 5 ms apart is more than half a frame: not the same frame
  EXPECT_EQ(ComputeDoaMetrics(gt, {{2.005, 0.0, 1.0}}).matched, 0u);
}

TEST(DoaMetrics, BadInput) {
  ExpectErrorContaining<InputError>([] { ComputeDoaMetrics({}, {{1.0, 0.0, 1.0}}); },
                                    {"DOA ground truth has no active source in any frame"});
  ExpectErrorContaining<InputError>(
      [] { ComputeDoaMetrics({Truth(1.0, 1, 0.0)}, {{50.0, 0.0, 1.0}}); },
      {"DOA estimates and ground truth do not overlap in time",
       "(estimates 50.000000–50.000000 s, ground truth 1.000000–1.000000 s)"});
  ExpectErrorContaining<ConfigError>(
      [] { ComputeDoaMetrics({Truth(1.0, 1, 0.0)}, {}, {.gate_deg = 0.0}); },
      {"DoaMetricsOptions::gate_deg = 0", "violated: gate_deg > 0 && gate_deg <= 180"});
}

}  // namespace
}  // namespace doaslam::eval
