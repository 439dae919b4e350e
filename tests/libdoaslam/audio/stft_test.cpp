// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/audio/stft.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

// Frames from irregular pushes equal the windowed DFT of samples [t*H, t*H + N), computed
// directly in double precision, with centre timestamps (t*H + N/2) / fs.
TEST(Stft, StreamingMatchesDirectWindowedDft) {
  const StftOptions options;  // 16 kHz, Hamming 256, hop 128, bins 1..63
  const int m = 3;
  const Eigen::Index n = 4000;
  std::mt19937 rng(3);
  std::normal_distribution<float> gauss;
  Eigen::MatrixXf x(m, n);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = gauss(rng);

  Stft stft(m, options);
  std::vector<Eigen::MatrixXcf> frames;
  std::vector<double> times;
  Eigen::Index pos = 0;
  for (Eigen::Index block : {0, 1, 37, 255, 1000, 129, 2578}) {
    stft.Push(x.middleCols(pos, block), [&](const Eigen::MatrixXcf& X, double t_s) {
      frames.push_back(X);
      times.push_back(t_s);
    });
    pos += block;
  }
  ASSERT_EQ(pos, n);
  ASSERT_EQ(static_cast<Eigen::Index>(frames.size()), (n - 256) / 128 + 1);
  EXPECT_EQ(stft.NumFrames(), static_cast<long long>(frames.size()));
  for (std::size_t t = 0; t < frames.size(); t += 7) {
    EXPECT_DOUBLE_EQ(times[t], (static_cast<double>(t) * 128 + 128) / 16000.0);
    ASSERT_EQ(frames[t].rows(), m);
    ASSERT_EQ(frames[t].cols(), 63);
    for (int ch = 0; ch < m; ++ch) {
      for (int k = 1; k <= 63; k += 9) {
        std::complex<double> ref = 0.0;
        for (int i = 0; i < 256; ++i) {
          const double w = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / 255.0);
          ref += w * x(ch, static_cast<Eigen::Index>(t) * 128 + i) *
                 std::polar(1.0, -2.0 * std::numbers::pi * k * i / 256.0);
        }
        // float FFT of unit-variance input: relative accuracy ~1e-6, absolute ~1e-4
        EXPECT_NEAR(frames[t](ch, k - 1).real(), ref.real(), 2e-3) << "frame " << t << " bin " << k;
        EXPECT_NEAR(frames[t](ch, k - 1).imag(), ref.imag(), 2e-3) << "frame " << t << " bin " << k;
      }
    }
  }
}

// 16 kHz with hop 128 gives 125 frames per second; a custom band keeps only its bins.
TEST(Stft, FrameRateAndBand) {
  StftOptions options;
  options.first_bin = 10;
  options.last_bin = 20;
  EXPECT_EQ(options.NumBins(), 11);
  EXPECT_DOUBLE_EQ(options.BinFrequency_hz(10), 625.0);
  Stft stft(2, options);
  int frames = 0;
  stft.Push(Eigen::MatrixXf::Zero(2, 16000 + 128), [&](const Eigen::MatrixXcf& X, double) {
    EXPECT_EQ(X.cols(), 11);
    ++frames;
  });
  EXPECT_EQ(frames, 125);
  EXPECT_DOUBLE_EQ(stft.FrameCentre_s(125) - stft.FrameCentre_s(0), 1.0);
}

TEST(Stft, RejectsBadOptions) {
  StftOptions nyquist;
  nyquist.last_bin = 128;
  ExpectErrorContaining<ConfigError>(
      [&] { Stft(7, nyquist); },
      {"StftOptions::last_bin = 128",
       "violated: last_bin >= first_bin && last_bin < frame_samples / 2"});
  StftOptions dc;
  dc.first_bin = 0;
  ExpectErrorContaining<ConfigError>([&] { Stft(7, dc); },
                                     {"StftOptions::first_bin = 0", "violated: first_bin >= 1"});
  StftOptions hop;
  hop.hop_samples = 300;
  ExpectErrorContaining<ConfigError>(
      [&] { Stft(7, hop); },
      {"StftOptions::hop_samples = 300",
       "violated: 1 <= hop_samples <= 256"});
  ExpectErrorContaining<InputError>([] { Stft(0, StftOptions{}); },
                                    {"Stft: 0 channels; at least 1 is needed"});
}

}  // namespace
}  // namespace doaslam
