// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/noise.hpp"

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "doaslam/audio/real_fft.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

double Rms(const Eigen::VectorXf& x) {
  return std::sqrt(x.cast<double>().squaredNorm() / static_cast<double>(x.size()));
}

// Mean power in bins [lo, hi) of a 4096-point periodogram averaged over the signal.
double BandPower(const Eigen::VectorXf& x, int lo, int hi) {
  const int n = 4096;
  RealFft fft(n);
  std::vector<std::complex<float>> X(static_cast<std::size_t>(fft.NumBins()));
  double p = 0.0;
  for (Eigen::Index s = 0; s + n <= x.size(); s += n) {
    fft.Forward(x.data() + s, X.data());
    for (int k = lo; k < hi; ++k) p += std::norm(X[static_cast<std::size_t>(k)]);
  }
  return p / (hi - lo);
}

TEST(Noise, WhiteIsSeededAndScaled) {
  EXPECT_TRUE(WhiteNoise(1000, 4, 0.3) == WhiteNoise(1000, 4, 0.3));
  EXPECT_FALSE(WhiteNoise(1000, 4, 0.3) == WhiteNoise(1000, 5, 0.3));
  EXPECT_NEAR(Rms(WhiteNoise(100000, 4, 0.3)), 0.3, 0.003);
}

// Pink noise: power per bin falls as 1/f, i.e. ~3 dB per octave (bins 64–128 vs 512–1024: 9 dB).
TEST(Noise, PinkHasOneOverFSpectrum) {
  const Eigen::VectorXf x = PinkNoise(1 << 20, 7, 0.5);
  EXPECT_NEAR(Rms(x), 0.5, 1e-4);
  const double drop_db = 10.0 * std::log10(BandPower(x, 64, 128) / BandPower(x, 512, 1024));
  EXPECT_NEAR(drop_db, 10.0 * std::log10(8.0), 0.5);
  EXPECT_TRUE(PinkNoise(999, 7) == PinkNoise(999, 7));
  EXPECT_EQ(PinkNoise(999, 7).size(), 999);
}

// A 48 kHz stereo file becomes a 16 kHz mono source signal (channel mean), tone level kept.
TEST(Noise, SourceSignalFromWavResamplesAndMixesDown) {
  const doaslam::testing::TempDir dir;
  const auto file = dir.Path() / "stereo.wav";
  AudioSignal stereo{.sample_rate_hz = 48000.0, .samples = Eigen::MatrixXf(2, 48000)};
  for (Eigen::Index n = 0; n < 48000; ++n) {
    const double s = std::sin(2.0 * std::numbers::pi * 440.0 * static_cast<double>(n) / 48000.0);
    stereo.samples(0, n) = static_cast<float>(0.6 * s);
    stereo.samples(1, n) = static_cast<float>(0.2 * s);
  }
  dataset::WriteWav(file, stereo);
  const Eigen::VectorXf x = SourceSignalFromWav(file, 16000.0);
  EXPECT_NEAR(static_cast<double>(x.size()), 16000.0, 2.0);
  EXPECT_NEAR(Rms(x.segment(2000, 12000)), 0.4 / std::sqrt(2.0), 0.005);
  std::filesystem::remove(file);
  ExpectErrorContaining<IoError>([&] { SourceSignalFromWav(file, 16000.0); },
                                 {"cannot read sound file '" + file.string() + "'"});
  ExpectErrorContaining<InputError>([&] { SourceSignalFromWav(file, -1.0); },
                                    {"fs_hz = -1", "violated: fs_hz > 0"});
}

}  // namespace
}  // namespace doaslam::sim
