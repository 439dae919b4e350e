// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/sensor_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"

namespace doaslam::sim {
namespace {

AudioSignal TonePa(double level_db_spl, double f_hz, double fs_hz, Eigen::Index n) {
  AudioSignal s{.sample_rate_hz = fs_hz, .samples = Eigen::MatrixXf(2, n)};
  const double peak = std::sqrt(2.0) * DbSplToPascal(level_db_spl);
  for (Eigen::Index i = 0; i < n; ++i) {
    s.samples.col(i).setConstant(static_cast<float>(
        peak * std::sin(2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz)));
  }
  return s;
}

// E10: a 94 dB SPL, 1 kHz tone reads −22 dBFS; the self-noise floor alone reads −87 dBFS (±0.1 dB).
TEST(SensorModel, AzureKinectCalibration) {
  EXPECT_NEAR(DbSplToPascal(94.0), 1.0024, 1e-4);
  EXPECT_NEAR(PascalToDbSpl(DbSplToPascal(37.5)), 37.5, 1e-12);
  const SensorOutput tone =
      Digitize(TonePa(94.0, 1000.0, 16000.0, 16000), {.add_self_noise = false});
  EXPECT_NEAR(RmsDbfs(tone.signal.samples.row(0).transpose()), -22.0, 0.1);
  EXPECT_FALSE(tone.Clipped());
  const SensorOutput floor =
      Digitize({.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf::Zero(2, 64000)});
  EXPECT_NEAR(RmsDbfs(floor.signal.samples.row(1).transpose()), -87.0, 0.1);
}

// 120 dB SPL exceeds the 116 dB SPL acoustic overload: reported and limited, not an exception.
TEST(SensorModel, ClippingIsDetectedAndReported) {
  const SensorOutput loud =
      Digitize(TonePa(120.0, 500.0, 16000.0, 1600), {.add_self_noise = false});
  EXPECT_TRUE(loud.Clipped());
  EXPECT_GT(loud.num_clipped_samples, 100);
  EXPECT_NEAR(loud.peak_dbfs, 120.0 - 116.0, 0.05);
  EXPECT_LE(loud.signal.samples.cwiseAbs().maxCoeff(), 1.0f);
  const SensorOutput quiet =
      Digitize(TonePa(110.0, 500.0, 16000.0, 1600), {.add_self_noise = false});
  EXPECT_FALSE(quiet.Clipped());
}

TEST(SensorModel, SeededNoiseAndBadInput) {
  const AudioSignal silence{.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf::Zero(2, 100)};
  EXPECT_TRUE(Digitize(silence, {.seed = 9}).signal.samples ==
              Digitize(silence, {.seed = 9}).signal.samples);
  EXPECT_FALSE(Digitize(silence, {.seed = 9}).signal.samples ==
               Digitize(silence, {.seed = 8}).signal.samples);
  AudioSignal bad = silence;
  bad.samples(1, 5) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(Digitize(bad), InputError);
  EXPECT_THROW(Digitize(silence, {.dbfs_at_94_db_spl = std::nan("")}), ConfigError);
}

}  // namespace
}  // namespace doaslam::sim
