// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/dprtf_estimator.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "doaslam/audio/stft.hpp"
#include "doaslam/doa/candidate_grid.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/free_field_synth.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

constexpr double kFs = 16000.0;

// STFT frames of one free-field source at azimuth_deg switching on after 0.5 s.
std::vector<Eigen::MatrixXcf> SourceFrames(double azimuth_deg, double duration_s) {
  const auto n = static_cast<Eigen::Index>(duration_s * kFs);
  const Eigen::VectorXf s = test::SteadyNoise(n, kFs, 0.5, 8);
  const double az = test::Deg(azimuth_deg);
  const Eigen::MatrixXf x = test::SynthesizeFreeField(
      AzureKinectArray(), {{[az](double) { return az; }, s}}, kFs, 30.0, 9);
  std::vector<Eigen::MatrixXcf> frames;
  Stft stft(7, {});
  stft.Push(x, [&](const Eigen::MatrixXcf& X, double) { frames.push_back(X); });
  return frames;
}

// The information-form solve (Cholesky with the DP block last, Schur complement) equals the DP
// block of a direct double-precision inverse of the same loaded R (ALGORITHMS.md §2.3–2.4, Eq. 3).
TEST(DprtfEstimator, InformationFormMatchesDirectInverse) {
  const auto frames = SourceFrames(40.0, 1.2);
  DprtfOptions options;
  DprtfEstimator estimator(7, 63, options);
  DprtfFeatures features;
  int checked = 0;
  for (const auto& X : frames) {
    estimator.Update(X, features);
    if (features.Size() == 0) continue;
    for (int b : {5, 20, 40}) {
      const Eigen::MatrixXcd R = estimator.InformationMatrix(b).cast<std::complex<double>>();
      if ((R - options.initial_r * Eigen::MatrixXcd::Identity(56, 56)).norm() < 1e-9) continue;
      const double loading = options.diagonal_loading * R.diagonal().real().sum() / 56.0;
      const Eigen::MatrixXcd inv = (R + loading * Eigen::MatrixXcd::Identity(56, 56)).inverse();
      Eigen::MatrixXcd D(7, 7);
      for (int m = 0; m < 7; ++m) {
        for (int r = 0; r < 7; ++r)
          D(m, r) = inv(estimator.UnknownIndex(m, 0), estimator.UnknownIndex(r, 0));
      }
      const Eigen::MatrixXcd ours = estimator.DpBlock(b).cast<std::complex<double>>();
      // float Cholesky of the loaded R (condition up to ~1e5 by the loading of 1e-5): the DP
      // block agrees to ~10 %, the ratios D(m,r) / D(r,r) that make the features to ~1e-3
      EXPECT_LE((ours - D).norm(), 0.15 * D.norm()) << "bin " << b;
      for (int r : {0, 3}) {
        EXPECT_LE((ours.col(r) / ours(r, r) - D.col(r) / D(r, r)).norm(), 1e-2) << "bin " << b;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

// For one far-field source the DP-RTF of mic j w.r.t. mic 0, D(j,0)/D(0,0), is the free-field
// phase e^{-j w_k (t_j - t_0)}: compare its phase with the true delay at a few bins.
TEST(DprtfEstimator, RecoversFreeFieldRelativeTransferFunction) {
  const double az_deg = -70.0;
  const auto frames = SourceFrames(az_deg, 1.5);
  DprtfEstimator estimator(7, 63, {});
  DprtfFeatures features;
  for (const auto& X : frames) estimator.Update(X, features);
  ASSERT_GT(features.Size(), 0);
  const double az = test::Deg(az_deg);
  const Eigen::Vector3d u(std::cos(az), std::sin(az), 0.0);
  const ArrayGeometry array = AzureKinectArray();
  for (int b : {7, 15, 31}) {
    const double omega = 2.0 * std::numbers::pi * (b + 1) * kFs / 256.0;
    const Eigen::MatrixXcf& D = estimator.DpBlock(b);
    for (int j = 1; j < 7; ++j) {
      const double tdoa_s =
          -(array.mic_positions_m.col(j) - array.mic_positions_m.col(0)).dot(u) / 343.0;
      const std::complex<double> rtf = std::complex<double>(D(j, 0) / D(0, 0));
      const double phase_error = std::abs(std::arg(rtf * std::polar(1.0, omega * tdoa_s)));
      EXPECT_LT(phase_error, 0.1) << "bin " << b << " mic "
                                  << j;  // rad; 0.1 rad ~ 2 us at 8 kHz*pi
      EXPECT_NEAR(std::abs(rtf), 1.0, 0.1) << "bin " << b << " mic " << j;
    }
  }
}

// Bins are solved in groups of SIMD lanes: a bin's DP block must not depend, to the last bit, on
// which other bins share its group or are speech in the same frame, so that the group width chosen
// for the CPU (DpBlockBatch::kLanes) cannot change the localiser's output. Each bin switches
// between a plane wave and sensor noise on its own schedule, so groups mix speech and non-speech
// lanes; every bin of a 63-bin estimator must equal a one-bin estimator fed with that bin alone
// (the frame-skip rule is disabled so both classify every bin on its own).
TEST(DprtfEstimator, BinsOfALaneGroupAreIndependent) {
  std::mt19937 rng(4);
  std::normal_distribution<float> gauss;
  const int num_bins = 63;
  std::vector<Eigen::MatrixXcf> frames;
  for (int t = 0; t < 400; ++t) {
    Eigen::MatrixXcf X(7, num_bins);
    for (int b = 0; b < num_bins; ++b) {
      // on for 30 of every 90 + 5 (b % 7) frames, shifted per bin; the smoothed power falls back
      // below the speech threshold well within the off time
      const bool on = (t + 11 * b) % (90 + 5 * (b % 7)) < 30 && t > 60;
      const std::complex<float> s(gauss(rng), gauss(rng));
      for (int m = 0; m < 7; ++m) {
        const auto phase = 0.3f * static_cast<float>(m * (b + 1)) / 16.0f;
        const std::complex<float> noise(gauss(rng), gauss(rng));
        X(m, b) = (on ? 0.3f : 0.0f) * std::polar(1.0f, phase) * s + 0.05f * noise;
      }
    }
    frames.push_back(X);
  }
  DprtfOptions options;
  options.min_speech_fraction = 0.0;
  DprtfEstimator all(7, num_bins, options);
  const std::vector<int> bins = {0, 9, 17, 30, 47, 62};
  std::vector<DprtfEstimator> single;
  for (std::size_t k = 0; k < bins.size(); ++k) single.emplace_back(7, 1, options);
  DprtfFeatures features;
  int mixed_frames = 0;
  for (const auto& X : frames) {
    all.Update(X, features);
    mixed_frames += all.NumSpeechBins() > 0 && all.NumSpeechBins() < num_bins ? 1 : 0;
    for (std::size_t k = 0; k < bins.size(); ++k) {
      DprtfFeatures one;
      single[k].Update(X.col(bins[k]), one);
      // bit for bit: no lane's arithmetic involves another lane
      ASSERT_TRUE((all.DpBlock(bins[k]).array() == single[k].DpBlock(0).array()).all())
          << "bin " << bins[k] << " frame " << all.NumFrames();
      ASSERT_TRUE(
          (all.InformationMatrix(bins[k]).array() == single[k].InformationMatrix(0).array()).all())
          << "bin " << bins[k] << " frame " << all.NumFrames();
    }
  }
  EXPECT_GT(mixed_frames, 200);
}

// Warm-up frames and silence yield no features and no state changes beyond Eq. (1).
TEST(DprtfEstimator, WarmUpAndSilenceGiveNoFeatures) {
  DprtfEstimator estimator(7, 63, {});
  DprtfFeatures features;
  const Eigen::MatrixXcf silence = Eigen::MatrixXcf::Zero(7, 63);
  for (int t = 0; t < 100; ++t) EXPECT_EQ(estimator.Update(silence, features), 0);
  EXPECT_EQ(estimator.NumFrames(), 100);
  EXPECT_EQ(estimator.NumSpeechBins(), 0);
  EXPECT_TRUE(estimator.InformationMatrix(0).isApprox(1e-3f * Eigen::MatrixXcf::Identity(56, 56)));
}

TEST(DprtfEstimator, RejectsBadOptions) {
  ExpectErrorContaining<ConfigError>([] { DprtfEstimator(7, 63, {.lambda = 1.5}); },
                                     {"DprtfOptions::lambda = 1.5", "violated: lambda > 0 && lambda <= 1"});
  ExpectErrorContaining<InputError>([] { DprtfEstimator(1, 63, {}); },
                                    {"DprtfEstimator: 1 microphone(s); at least 2 are needed"});
  ExpectErrorContaining<ConfigError>(
      [] { DprtfEstimator(7, 63, {.speech_threshold = 2.0, .noise_threshold = 2.5}); },
      {"DprtfOptions::speech_threshold = 2", "violated: speech_threshold >= noise_threshold"});
}

}  // namespace
}  // namespace doaslam
