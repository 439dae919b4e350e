// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/robot_noise.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/sim/sensor_model.hpp"
#include "sim/test_signals.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;
using testing::HannDtftMagnitude;

// At constant speed the motor whine sits at pole_pairs·G·v/(2πr): the spectrum peaks there and
// not 1 % beside it; its level is tonal_db_spl_1m at v_ref (4π·p convention).
TEST(RobotNoise, WhineAtKinematicFrequency) {
  RobotNoiseOptions o{.rolling_db_spl_1m = -100.0, .jitter_std = 0.0};
  const double v = o.v_ref_mps, fs = o.fs_hz;
  const Eigen::VectorXf x = RobotNoise(Eigen::VectorXd::Constant(32000, v), o);
  const double f_whine =
      o.pole_pairs * o.gear_ratio * v / (2.0 * std::numbers::pi * o.wheel_radius_m);
  const auto magnitude = [&](double f_hz) { return HannDtftMagnitude(x, f_hz, fs); };
  EXPECT_GT(magnitude(f_whine), 30.0 * magnitude(1.01 * f_whine));
  EXPECT_GT(magnitude(f_whine), 30.0 * magnitude(0.99 * f_whine));
  // Hann-windowed DTFT of a sine of amplitude A over n samples peaks at A·n/4
  const double amplitude = 4.0 * magnitude(f_whine) / 32000.0 / (4.0 * std::numbers::pi);
  EXPECT_NEAR(PascalToDbSpl(amplitude / std::sqrt(2.0)), o.tonal_db_spl_1m, 0.2);
}

// Standing still leaves only the fan; equal seeds give identical output, different seeds differ.
TEST(RobotNoise, SilentAtRestAndSeeded) {
  RobotNoiseOptions o = RobotNoisePreset(dataset::SoundProfile::kLargeWheeled);
  o.fan_rpm = 0.0;
  EXPECT_EQ(RobotNoise(Eigen::VectorXd::Zero(1000), o).cwiseAbs().maxCoeff(), 0.0f);
  const Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(8000, 0.0, 1.0);
  o.seed = 3;
  const Eigen::VectorXf a = RobotNoise(ramp, o), b = RobotNoise(ramp, o);
  o.seed = 4;
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == RobotNoise(ramp, o));
}

// Lines at or above Nyquist are left out, however large the counts: with pole pairs, gear teeth
// and fan blades near INT_MAX every tonal and fan line is far above it, so the output is the
// rolling noise alone (a harmonic h·count computed in int wrapped to a negative, hence audible,
// frequency)
TEST(RobotNoise, CountsNearIntMaxPutEveryLineAboveNyquist) {
  const int huge = std::numeric_limits<int>::max();
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(4000, 0.5);
  const RobotNoiseOptions counts{.pole_pairs = huge, .gear_teeth = huge, .num_harmonics = 1000,
                                 .fan_rpm = 3000.0, .fan_blades = huge};
  const RobotNoiseOptions silent_lines{.tonal_db_spl_1m = -100.0, .fan_db_spl_1m = -100.0};
  const Eigen::VectorXf x = RobotNoise(v, counts), rolling = RobotNoise(v, silent_lines);
  ASSERT_TRUE(x.allFinite());
  // -100 dB SPL lines add at most 4π·2e-10·sqrt(2) Pa·m per line to the rolling noise
  EXPECT_LT((x - rolling).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_GT(rolling.cwiseAbs().maxCoeff(), 1e-3f);
}

TEST(RobotNoise, SpeedProfileAndBadInput) {
  Trajectory t(2);
  t[1].t_s = 2.0;
  t[1].world_from_body.translation() = Eigen::Vector3d(1.2, 1.6, 0.0);
  const Eigen::VectorXd v = SpeedProfile(t, 0.0, 16000, 16000.0);
  EXPECT_NEAR(v(8000), 1.0, 1e-9);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(10);
  bad(3) = -1.0;
  ExpectErrorContaining<InputError>([&] { RobotNoise(bad, {}); },
                                    {"speed_mps[3] = -1", "violated: finite and >= 0"});
  ExpectErrorContaining<ConfigError>(
      [] { RobotNoise(Eigen::VectorXd::Ones(10), {.gear_ratio = 0.0}); },
      {"RobotNoiseOptions::gear_ratio = 0",
       "violated: std::isfinite(gear_ratio) && gear_ratio > 0.0"});
  ExpectErrorContaining<ConfigError>(
      [] {
        RobotNoise(Eigen::VectorXd::Ones(10),
                   {.tonal_db_spl_1m = std::numeric_limits<double>::infinity()});
      },
      {"RobotNoiseOptions::tonal_db_spl_1m = inf", "violated: -100 <= tonal_db_spl_1m <= 160"});
  ExpectErrorContaining<InputError>(
      [] { RobotNoisePreset(dataset::SoundProfile::kSilent); },
      {"RobotNoisePreset: a silent robot makes no noise"});
}

}  // namespace
}  // namespace doaslam::sim
