// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/robot_noise.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/sim/sensor_model.hpp"

namespace doaslam::sim {
namespace {

// |DTFT| of Hann-windowed x at f_hz.
double Magnitude(const Eigen::VectorXf& x, double f_hz, double fs_hz) {
  std::complex<double> acc = 0.0;
  const auto n = static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / n);
    acc += w * static_cast<double>(x(i)) *
           std::polar(1.0, -2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz);
  }
  return std::abs(acc);
}

// At constant speed the motor whine sits at pole_pairs·G·v/(2πr): the spectrum peaks there and
// not 1 % beside it; its level is tonal_db_spl_1m at v_ref (4π·p convention).
TEST(RobotNoise, WhineAtKinematicFrequency) {
  RobotNoiseOptions o{.rolling_db_spl_1m = -100.0, .jitter_std = 0.0};
  const double v = o.v_ref_mps, fs = o.fs_hz;
  const Eigen::VectorXf x = RobotNoise(Eigen::VectorXd::Constant(32000, v), o);
  const double f_whine =
      o.pole_pairs * o.gear_ratio * v / (2.0 * std::numbers::pi * o.wheel_radius_m);
  EXPECT_GT(Magnitude(x, f_whine, fs), 30.0 * Magnitude(x, 1.01 * f_whine, fs));
  EXPECT_GT(Magnitude(x, f_whine, fs), 30.0 * Magnitude(x, 0.99 * f_whine, fs));
  // Hann-windowed DTFT of a sine of amplitude A over n samples peaks at A·n/4
  const double amplitude = 4.0 * Magnitude(x, f_whine, fs) / 32000.0 / (4.0 * std::numbers::pi);
  EXPECT_NEAR(PascalToDbSpl(amplitude / std::sqrt(2.0)), o.tonal_db_spl_1m, 0.2);
}

// Standing still leaves only the fan; equal seeds give identical output, different seeds differ.
TEST(RobotNoise, SilentAtRestAndSeeded) {
  RobotNoiseOptions o = RobotNoisePreset(RobotKind::kLargeWheeled);
  o.fan_rpm = 0.0;
  EXPECT_EQ(RobotNoise(Eigen::VectorXd::Zero(1000), o).cwiseAbs().maxCoeff(), 0.0f);
  const Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(8000, 0.0, 1.0);
  o.seed = 3;
  const Eigen::VectorXf a = RobotNoise(ramp, o), b = RobotNoise(ramp, o);
  o.seed = 4;
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == RobotNoise(ramp, o));
}

TEST(RobotNoise, SpeedProfileAndBadInput) {
  Trajectory t(2);
  t[1].t_s = 2.0;
  t[1].world_from_body.translation() = Eigen::Vector3d(1.2, 1.6, 0.0);
  const Eigen::VectorXd v = SpeedProfile(t, 0.0, 16000, 16000.0);
  EXPECT_NEAR(v(8000), 1.0, 1e-9);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(10);
  bad(3) = -1.0;
  try {
    RobotNoise(bad, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("speed_mps[3] = -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RobotNoise(Eigen::VectorXd::Ones(10), {.gear_ratio = 0.0}), ConfigError);
  EXPECT_THROW(ParseRobotKind("drone"), InputError);
  EXPECT_EQ(ParseRobotKind(ToString(RobotKind::kLargeWheeled)), RobotKind::kLargeWheeled);
}

}  // namespace
}  // namespace doaslam::sim
