// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/diffuse_noise.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "doaslam/audio/real_fft.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

// Welch cross-spectral matrix (Hann, nfft, hop nfft/4) of all channel pairs; returns S[i][j][k].
std::vector<std::vector<std::vector<std::complex<double>>>> WelchSpectra(const Eigen::MatrixXf& x,
                                                                         int nfft) {
  const auto M = static_cast<std::size_t>(x.rows());
  RealFft fft(nfft);
  const auto bins = static_cast<std::size_t>(fft.NumBins());
  std::vector<std::vector<std::vector<std::complex<double>>>> S(
      M,
      std::vector<std::vector<std::complex<double>>>(M, std::vector<std::complex<double>>(bins)));
  std::vector<float> frame(static_cast<std::size_t>(nfft));
  std::vector<std::vector<std::complex<float>>> X(M, std::vector<std::complex<float>>(bins));
  for (Eigen::Index start = 0; start + nfft <= x.cols(); start += nfft / 4) {
    for (std::size_t m = 0; m < M; ++m) {
      for (int n = 0; n < nfft; ++n) {
        const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / nfft);
        frame[static_cast<std::size_t>(n)] =
            static_cast<float>(w * x(static_cast<Eigen::Index>(m), start + n));
      }
      fft.Forward(frame.data(), X[m].data());
    }
    for (std::size_t i = 0; i < M; ++i) {
      for (std::size_t j = 0; j < M; ++j) {
        for (std::size_t k = 0; k < bins; ++k) {
          S[i][j][k] += std::complex<double>(X[i][k]) * std::conj(std::complex<double>(X[j][k]));
        }
      }
    }
  }
  return S;
}

class DiffuseCoherenceTest : public ::testing::TestWithParam<DiffuseField> {};

// The Welch coherence of the Azure Kinect diffuse noise follows sinc (spherical) or J₀
// (cylindrical) within 0.1 in every bin above DC for all 21 microphone pairs; the imaginary part
// stays below 0.1 as well.
TEST_P(DiffuseCoherenceTest, MatchesTheoryForKinectPairs) {
  const ArrayGeometry array = AzureKinectArray();
  const double fs = 8000.0;
  const DiffuseNoiseOptions options{.field = GetParam(), .fs_hz = fs, .seed = 5};
  const AudioSignal noise = DiffuseNoise(array, static_cast<Eigen::Index>(60 * fs), options);
  const int nfft = 512;
  const auto S = WelchSpectra(noise.samples, nfft);
  double worst = 0.0;
  for (int i = 0; i < 7; ++i) {
    for (int j = i + 1; j < 7; ++j) {
      const double d_m = (array.mic_positions_m.col(i) - array.mic_positions_m.col(j)).norm();
      for (int k = 1; k <= nfft / 2; ++k) {
        const auto ii = static_cast<std::size_t>(i), jj = static_cast<std::size_t>(j);
        const auto kk = static_cast<std::size_t>(k);
        const std::complex<double> coh =
            S[ii][jj][kk] / std::sqrt(S[ii][ii][kk].real() * S[jj][jj][kk].real());
        const double theory = DiffuseCoherence(GetParam(), k * fs / nfft, d_m, 343.0);
        worst = std::max({worst, std::abs(coh.real() - theory), std::abs(coh.imag())});
      }
    }
  }
  EXPECT_LT(worst, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Fields, DiffuseCoherenceTest,
                         ::testing::Values(DiffuseField::kSpherical, DiffuseField::kCylindrical),
                         [](const auto& info) { return ToString(info.param); });

// First zeros of sinc(ωd/c) at c/(2d) for the 40 and 80 mm pairs.
TEST(DiffuseNoise, CoherenceZeros) {
  EXPECT_NEAR(DiffuseCoherence(DiffuseField::kSpherical, 343.0 / (2 * 0.04), 0.04, 343.0), 0.0,
              1e-12);
  EXPECT_NEAR(DiffuseCoherence(DiffuseField::kSpherical, 343.0 / (2 * 0.08), 0.08, 343.0), 0.0,
              1e-12);
  EXPECT_DOUBLE_EQ(DiffuseCoherence(DiffuseField::kCylindrical, 0.0, 0.04, 343.0), 1.0);
  EXPECT_NEAR(
      DiffuseCoherence(DiffuseField::kCylindrical,
                       2.404825557695773 * 343.0 / (2 * std::numbers::pi * 0.04), 0.04, 343.0),
      0.0, 1e-9);
}

TEST(DiffuseNoise, SeededAndScaled) {
  const ArrayGeometry array = AzureKinectArray();
  const AudioSignal a = DiffuseNoise(array, 16000, {.rms = 0.5, .seed = 3});
  const AudioSignal b = DiffuseNoise(array, 16000, {.rms = 0.5, .seed = 3});
  const AudioSignal c = DiffuseNoise(array, 16000, {.rms = 0.5, .seed = 4});
  EXPECT_TRUE(a.samples == b.samples);
  EXPECT_FALSE(a.samples == c.samples);
  for (int m = 0; m < 7; ++m) {
    const double rms = std::sqrt(a.samples.row(m).cast<double>().squaredNorm() / 16000.0);
    EXPECT_NEAR(rms, 0.5, 0.03) << "channel " << m;
  }
  ExpectErrorContaining<ConfigError>(
      [&] { DiffuseNoise(array, 100, {.segment_samples = 7}); },
      {"DiffuseNoiseOptions::segment_samples = 7",
       "violated: segment_samples >= 16 && segment_samples <= (1 << 20) &&"});
  ExpectErrorContaining<InputError>(
      [] { ParseDiffuseField("planar"); },
      {"diffuse field 'planar' is unknown", "(known: spherical, cylindrical)"});
}

}  // namespace
}  // namespace doaslam::sim
