// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/sensor_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

AudioSignal TonePa(double level_db_spl, double f_hz, double fs_hz, Eigen::Index n) {
  AudioSignal s{.sample_rate_hz = fs_hz, .samples = Eigen::MatrixXf(2, n)};
  const double peak = std::sqrt(2.0) * DbSplToPascal(level_db_spl);
  for (Eigen::Index i = 0; i < n; ++i) {
    s.samples.col(i).setConstant(static_cast<float>(
        peak * std::sin(2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz)));
  }
  return s;
}

// A 94 dB SPL, 1 kHz tone reads −22 dBFS; the self-noise floor alone reads −87 dBFS (±0.1 dB).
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

// The device samples at 48 kHz and the host decimates to 16 kHz (ALGORITHMS.md §7.6): tones below
// 8 kHz keep their level (±0.1 dB), tones above it are rejected by at least 60 dB.
TEST(SensorModel, DecimationTo16kHzPassesTheBandAndRejectsAliases) {
  const double fs_in = 48000.0, fs_out = 16000.0;
  const Eigen::Index n = 48000;
  const SensorOptions options{.add_self_noise = false, .output_rate_hz = fs_out};
  // level of the middle half of channel 0, away from the converter's start and end transients
  const auto level_dbfs = [](const SensorOutput& out) {
    const Eigen::Index frames = out.signal.NumFrames();
    return RmsDbfs(out.signal.samples.row(0).segment(frames / 4, frames / 2).transpose());
  };
  const double reference_dbfs =
      level_dbfs(Digitize(TonePa(94.0, 1000.0, fs_in, n), {.add_self_noise = false}));
  for (double f_hz : {1000.0, 3000.0, 6000.0, 7000.0}) {
    const SensorOutput out = Digitize(TonePa(94.0, f_hz, fs_in, n), options);
    EXPECT_EQ(out.signal.sample_rate_hz, fs_out);
    EXPECT_NEAR(static_cast<double>(out.signal.NumFrames()), static_cast<double>(n) / 3.0, 1.0);
    EXPECT_NEAR(level_dbfs(out), reference_dbfs, 0.1) << f_hz << " Hz";
  }
  for (double f_hz : {9000.0, 12000.0, 20000.0}) {
    const SensorOutput out = Digitize(TonePa(94.0, f_hz, fs_in, n), options);
    EXPECT_LT(level_dbfs(out) - reference_dbfs, -60.0) << f_hz << " Hz";
  }
  ExpectErrorContaining<ConfigError>(
      [&] { Digitize(TonePa(94.0, 1000.0, fs_in, 100), {.output_rate_hz = -16000.0}); },
      {"SensorOptions::output_rate_hz = -16000",
       "violated: 250 <= output_rate_hz <= 384000"});
}

TEST(SensorModel, SeededNoiseAndBadInput) {
  const AudioSignal silence{.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf::Zero(2, 100)};
  EXPECT_TRUE(Digitize(silence, {.seed = 9}).signal.samples ==
              Digitize(silence, {.seed = 9}).signal.samples);
  EXPECT_FALSE(Digitize(silence, {.seed = 9}).signal.samples ==
               Digitize(silence, {.seed = 8}).signal.samples);
  AudioSignal bad = silence;
  bad.samples(1, 5) = std::numeric_limits<float>::infinity();
  ExpectErrorContaining<InputError>([&] { Digitize(bad); },
                                    {"Digitize", "the pressure signal has a non-finite sample"});
  ExpectErrorContaining<ConfigError>(
      [&] { Digitize(silence, {.dbfs_at_94_db_spl = std::nan("")}); },
      {"SensorOptions::dbfs_at_94_db_spl = nan", "violated: -200 <= dbfs_at_94_db_spl <= 94"});
}

}  // namespace
}  // namespace doaslam::sim
