// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/audio/real_fft.hpp"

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

class RealFftTest : public ::testing::TestWithParam<int> {};

// The FFT must equal the textbook DFT sum, computed here in double precision.
TEST_P(RealFftTest, MatchesBruteForceDft) {
  const int n = GetParam();
  std::mt19937 rng(7);
  std::normal_distribution<float> noise;
  std::vector<float> x(static_cast<std::size_t>(n));
  for (auto& v : x) v = noise(rng);

  RealFft fft(n);
  std::vector<std::complex<float>> X(static_cast<std::size_t>(fft.NumBins()));
  fft.Forward(x.data(), X.data());
  for (int k = 0; k < fft.NumBins(); ++k) {
    std::complex<double> ref = 0.0;
    for (int t = 0; t < n; ++t) {
      ref += static_cast<double>(x[static_cast<std::size_t>(t)]) *
             std::polar(1.0, -2.0 * std::numbers::pi * k * t / n);
    }
    EXPECT_NEAR(X[static_cast<std::size_t>(k)].real(), ref.real(), 1e-3 * std::sqrt(n)) << "bin " << k;
    EXPECT_NEAR(X[static_cast<std::size_t>(k)].imag(), ref.imag(), 1e-3 * std::sqrt(n)) << "bin " << k;
  }

  // inverse is unscaled: x = Inverse(Forward(x)) / n
  std::vector<float> y(static_cast<std::size_t>(n));
  fft.Inverse(X.data(), y.data());
  for (int t = 0; t < n; ++t) {
    EXPECT_NEAR(y[static_cast<std::size_t>(t)] / static_cast<float>(n), x[static_cast<std::size_t>(t)], 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, RealFftTest, ::testing::Values(2, 16, 256, 510));

TEST(RealFft, RejectsTooSmallSize) {
  ExpectErrorContaining<ConfigError>([] { RealFft fft(1); }, {"RealFft: n = 1", "violated: n >= 2"});
}

}  // namespace
}  // namespace doaslam
