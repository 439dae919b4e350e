// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/trajectory_error.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::eval {
namespace {

using doaslam::testing::ExpectErrorContaining;

Trajectory Wiggly(int n, double dt_s) {
  Trajectory t;
  for (int i = 0; i < n; ++i) {
    const double s = i * dt_s;
    StampedPose p{.t_s = 100.0 + s};
    p.world_from_body.linear() =
        Eigen::AngleAxisd(0.4 * std::sin(s), Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
    p.world_from_body.translation() = Eigen::Vector3d(std::sin(s), 0.5 * std::cos(1.3 * s), 0.2 * s);
    t.push_back(p);
  }
  return t;
}

Trajectory Transformed(const Trajectory& t, const Eigen::Isometry3d& T, double scale) {
  Trajectory out = t;
  for (auto& p : out) {
    p.world_from_body.translation() = scale * p.world_from_body.translation();
    p.world_from_body = T * p.world_from_body;
  }
  return out;
}

Eigen::Isometry3d SomeRigid() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(3, -1, 2);
  return T;
}

TEST(Ate, RigidTransformHasZeroErrorAfterSe3Alignment) {
  const Trajectory gt = Wiggly(200, 0.03);
  const AteResult r = ComputeAte(gt, Transformed(gt, SomeRigid(), 1.0));
  EXPECT_EQ(r.translation_m.count, 200u);
  EXPECT_LT(r.translation_m.rmse, 1e-9);
  EXPECT_TRUE(r.alignment.reliable);
  // without alignment the error is the displacement the transform causes
  EXPECT_GT(ComputeAte(gt, Transformed(gt, SomeRigid(), 1.0), {.alignment = Alignment::kNone})
                .translation_m.rmse, 1.0);
}

TEST(Ate, ScaledTrajectoryIsZeroOnlyWithSim3) {
  const Trajectory gt = Wiggly(200, 0.03);
  const Trajectory est = Transformed(gt, SomeRigid(), 0.5);
  EXPECT_GT(ComputeAte(gt, est).translation_m.rmse, 0.05);
  const AteResult sim3 = ComputeAte(gt, est, {.alignment = Alignment::kSim3});
  EXPECT_LT(sim3.translation_m.rmse, 1e-9);
  EXPECT_NEAR(sim3.alignment.scale, 2.0, 1e-9);
}

// Horn's closed form with unit quaternions (JOSA A 4(4), 1987): an independent route to the same
// rigid alignment, so the ATE of a noisy estimate must agree.
Eigen::Matrix3d HornRotation(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y) {
  const Eigen::Matrix3Xd xc = x.colwise() - x.rowwise().mean();
  const Eigen::Matrix3Xd yc = y.colwise() - y.rowwise().mean();
  const Eigen::Matrix3d M = xc * yc.transpose();
  Eigen::Matrix4d N;
  N << M(0, 0) + M(1, 1) + M(2, 2), M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0),
      M(1, 2) - M(2, 1), M(0, 0) - M(1, 1) - M(2, 2), M(0, 1) + M(1, 0), M(2, 0) + M(0, 2),
      M(2, 0) - M(0, 2), M(0, 1) + M(1, 0), -M(0, 0) + M(1, 1) - M(2, 2), M(1, 2) + M(2, 1),
      M(0, 1) - M(1, 0), M(2, 0) + M(0, 2), M(1, 2) + M(2, 1), -M(0, 0) - M(1, 1) + M(2, 2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
  const Eigen::Vector4d q = eig.eigenvectors().col(3);
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
}

TEST(Ate, AgreesWithHornQuaternionAlignmentOnNoisyEstimate) {
  const Trajectory gt = Wiggly(150, 0.03);
  Trajectory est = Transformed(gt, SomeRigid(), 1.0);
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (auto& p : est) p.world_from_body.translation() += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));

  Eigen::Matrix3Xd x(3, 150), y(3, 150);
  for (int i = 0; i < 150; ++i) {
    x.col(i) = est[static_cast<std::size_t>(i)].world_from_body.translation();
    y.col(i) = gt[static_cast<std::size_t>(i)].world_from_body.translation();
  }
  const Eigen::Matrix3d R = HornRotation(x, y);
  const Eigen::Vector3d t = y.rowwise().mean() - R * x.rowwise().mean();
  double sse = 0.0;
  for (int i = 0; i < 150; ++i) sse += (R * x.col(i) + t - y.col(i)).squaredNorm();
  const double rmse = std::sqrt(sse / 150.0);

  const AteResult r = ComputeAte(gt, est);
  EXPECT_NEAR(r.translation_m.rmse, rmse, 1e-12);
  EXPECT_NEAR(r.translation_m.sse, sse, 1e-10);
  EXPECT_NEAR(r.translation_m.rmse, 0.01 * std::sqrt(3.0), 0.003);  // 1 cm per axis of noise
}

TEST(Ate, TooFewPairsAndDegenerateTrajectories) {
  const Trajectory gt = Wiggly(10, 0.03);
  Trajectory late = gt;
  for (auto& p : late) p.t_s += 5.0;
  ExpectErrorContaining<InputError>([&] { ComputeAte(gt, late); },
                                    {"only 0 pose pair(s) match", "at least 3 are needed", "--offset"});
  EXPECT_LT(ComputeAte(gt, late, {.association = {.max_difference_s = 0.02, .offset_s = -5.0}})
                .translation_m.rmse, 1e-9);

  Trajectory line = gt;
  for (std::size_t i = 0; i < line.size(); ++i) {
    line[i].world_from_body.translation() = Eigen::Vector3d(0.1 * static_cast<double>(i), 0, 0);
  }
  const AteResult r = ComputeAte(line, line);
  EXPECT_FALSE(r.alignment.reliable);
  EXPECT_NE(r.alignment.warning.find("collinear"), std::string::npos);
  EXPECT_TRUE(std::isfinite(r.translation_m.rmse));
}

// A scale outside [1e-6, 1e6] is refused (the alignment and the errors square the positions);
// errors whose squares overflow are named by the statistics; a spacing in frames is a whole
// number of them.
TEST(TrajectoryError, ScaleRangeOverflowAndFractionalFrameSpacingAreRefused) {
  const Trajectory gt = Wiggly(10, 0.03);
  ExpectErrorContaining<ConfigError>([&] { ComputeAte(gt, gt, {.scale = 1e308}); },
                                     {"AteOptions::scale = 1e+308"});
  ExpectErrorContaining<ConfigError>([&] { ComputeRpe(gt, gt, {.delta = 0.06, .scale = 1e-7}); },
                                     {"RpeOptions::scale = 1e-07"});
  ExpectErrorContaining<InputError>([] { ComputeStatistics({1e200, 1.0}); },
                                    {"the errors (largest 1e+200) overflow their sum of squares"});
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRpe(gt, gt, {.delta = 1.5, .delta_unit = DeltaUnit::kFrames}); },
      {"RpeOptions::delta = 1.5"});
  EXPECT_GT(ComputeRpe(gt, gt, {.delta = 2, .delta_unit = DeltaUnit::kFrames}).translation_m.count,
            0u);
}

TEST(Statistics, HandComputedValues) {
  const ErrorStatistics s = ComputeStatistics({3.0, 1.0, 4.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.sse, 30.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  ExpectErrorContaining<InputError>([] { ComputeStatistics({}); },
                                    {"no errors to summarise (no matched pairs)"});
}

// A yaw-rate error of 2 deg/s on a camera that only turns gives 2 deg of rotational RPE for every
// 1 s pair and no translational error; 30 frames at 30 Hz select the same pairs.
TEST(Rpe, ConstantRotationDriftGivesKnownError) {
  Trajectory gt, est;
  for (int i = 0; i < 301; ++i) {
    const double s = i / 30.0;
    StampedPose g{.t_s = s}, e{.t_s = s};
    g.world_from_body.linear() = Eigen::AngleAxisd(0.1 * s, Eigen::Vector3d::UnitY()).toRotationMatrix();
    e.world_from_body.linear() =
        Eigen::AngleAxisd(0.1 * s, Eigen::Vector3d::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisd(2.0 * s * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    gt.push_back(g);
    est.push_back(e);
  }
  const RpeResult r = ComputeRpe(gt, est, {.delta = 1.0, .delta_unit = DeltaUnit::kSeconds});
  EXPECT_EQ(r.rotation_deg.count, 301u - 31u);  // pairs ending on the last pose are skipped
  EXPECT_NEAR(r.rotation_deg.mean, 2.0, 1e-6);
  EXPECT_NEAR(r.rotation_deg.std, 0.0, 1e-6);
  EXPECT_NEAR(r.translation_m.max, 0.0, 1e-12);
  const RpeResult frames = ComputeRpe(gt, est, {.delta = 30, .delta_unit = DeltaUnit::kFrames});
  EXPECT_EQ(frames.rotation_deg.count, r.rotation_deg.count);
  EXPECT_NEAR(frames.rotation_deg.rmse, r.rotation_deg.rmse, 1e-12);
}

// evaluate_rpe.py drops a pair whose ground truth is more than 2 x numpy's median ground-truth
// interval away. Intervals 0.01, 0.01, 0.10, 0.36: the median is their middle two's mean, 0.055,
// so the limit is 0.11 s, and the estimate at 0.29 s (0.17 s from the nearest ground truth) ends
// both pairs it is in; with the upper middle value (0.10) as the median it would be kept.
TEST(Rpe, GroundTruthGapLimitUsesTheMedianOfAnEvenCount) {
  Trajectory gt, est;
  for (double t : {0.0, 0.01, 0.02, 0.12, 0.48}) gt.push_back({.t_s = t});
  for (double t : {0.0, 0.01, 0.02, 0.29, 0.48, 0.481}) est.push_back({.t_s = t});
  const RpeResult r = ComputeRpe(gt, est, {.delta = 1, .delta_unit = DeltaUnit::kFrames});
  EXPECT_EQ(r.translation_m.count, 2u);  // (0, 0.01) and (0.01, 0.02)
}

TEST(Rpe, PureTranslationDrift) {
  Trajectory gt, est;
  for (int i = 0; i < 101; ++i) {
    StampedPose g{.t_s = i * 0.1}, e{.t_s = i * 0.1};
    g.world_from_body.translation() = Eigen::Vector3d(i * 0.1, 0, 0);
    e.world_from_body.translation() = Eigen::Vector3d(i * 0.1 * 1.02, 0, 0);
    gt.push_back(g);
    est.push_back(e);
  }
  const RpeResult r = ComputeRpe(gt, est);  // delta 1 s = 1 m of travel, 2 % too long
  EXPECT_NEAR(r.translation_m.rmse, 0.02, 1e-9);
  EXPECT_NEAR(r.rotation_deg.max, 0.0, 1e-6);
}

}  // namespace
}  // namespace doaslam::eval
