// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/diffuse_noise.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "doaslam/audio/real_fft.hpp"
#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

// Per-bin mixing matrices C(k) = √D·Vᵀ with Γ(f_k) = V·D·Vᵀ (balanced mixing, ALGORITHMS.md §7.5).
std::vector<Eigen::MatrixXd> MixingMatrices(const ArrayGeometry& array,
                                            const DiffuseNoiseOptions& o) {
  const int M = array.NumMics(), bins = o.segment_samples / 2 + 1;
  std::vector<Eigen::MatrixXd> mixing(static_cast<std::size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    const double f_hz = k * o.fs_hz / o.segment_samples;
    Eigen::MatrixXd gamma(M, M);
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j < M; ++j) {
        const double d_m = (array.mic_positions_m.col(i) - array.mic_positions_m.col(j)).norm();
        gamma(i, j) = DiffuseCoherence(o.field, f_hz, d_m, o.c_mps);
      }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gamma);
    const Eigen::VectorXd sqrt_d = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    mixing[static_cast<std::size_t>(k)] = sqrt_d.asDiagonal() * eig.eigenvectors().transpose();
  }
  return mixing;
}

}  // namespace

std::string ToString(DiffuseField field) {
  return field == DiffuseField::kSpherical ? "spherical" : "cylindrical";
}

DiffuseField ParseDiffuseField(const std::string& name) {
  if (name == "spherical") return DiffuseField::kSpherical;
  if (name == "cylindrical") return DiffuseField::kCylindrical;
  throw InputError("diffuse field '" + name + "' is unknown (known: spherical, cylindrical)");
}

double DiffuseCoherence(DiffuseField field, double f_hz, double d_m, double c_mps) {
  const double x = 2.0 * std::numbers::pi * f_hz * d_m / c_mps;
  if (field == DiffuseField::kCylindrical) return std::cyl_bessel_j(0.0, x);
  return std::abs(x) < 1e-12 ? 1.0 : std::sin(x) / x;
}

void DiffuseNoiseOptions::Validate() const {
  DOASLAM_CHECK_RANGE("DiffuseNoiseOptions", fs_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  DOASLAM_CHECK_RANGE("DiffuseNoiseOptions", c_mps, 100.0, 2000.0);
  DOASLAM_CHECK_OPTION("DiffuseNoiseOptions", segment_samples,
                       segment_samples >= 16 && segment_samples <= (1 << 20) &&
                           segment_samples % 2 == 0);
  DOASLAM_CHECK_OPTION("DiffuseNoiseOptions", crossfade_samples,
                       crossfade_samples >= 0 && 2 * crossfade_samples <= segment_samples);
  // pascals: 1e4 Pa RMS is 174 dB SPL, beyond any sound a room holds
  DOASLAM_CHECK_RANGE("DiffuseNoiseOptions", rms, 0.0, 1e4);
}

AudioSignal DiffuseNoise(const ArrayGeometry& array, Eigen::Index num_frames,
                         const DiffuseNoiseOptions& options) {
  array.Validate();
  options.Validate();
  if (num_frames < 0) {
    throw InputError("num_frames = " + std::to_string(num_frames) + "; violated: num_frames >= 0");
  }
  const int M = array.NumMics(), K = options.segment_samples, fade = options.crossfade_samples;
  const std::vector<Eigen::MatrixXd> mixing = MixingMatrices(array, options);
  RealFft fft(K);
  const auto bins = static_cast<std::size_t>(fft.NumBins());
  std::mt19937_64 rng(options.seed);
  // E|X_k|² = K in every bin of the full spectrum gives unit variance after the 1/K inverse
  std::normal_distribution<double> normal(0.0, std::sqrt(0.5 * K));
  std::vector<std::complex<double>> N(static_cast<std::size_t>(M));
  std::vector<std::vector<std::complex<float>>> X(static_cast<std::size_t>(M),
                                                  std::vector<std::complex<float>>(bins));
  Eigen::MatrixXf segment(M, K);
  std::vector<float> time(static_cast<std::size_t>(K));
  Eigen::MatrixXf out = Eigen::MatrixXf::Zero(M, num_frames);
  const Eigen::Index hop = K - fade;
  for (Eigen::Index start = 0; start < num_frames; start += hop) {
    // one independent segment: per bin X = Cᵀ·N with N ~ CN(0, K), real DC and Nyquist bins
    for (std::size_t k = 0; k < bins; ++k) {
      const bool real_bin = k == 0 || k + 1 == bins;
      for (int j = 0; j < M; ++j) {
        N[static_cast<std::size_t>(j)] =
            real_bin ? std::complex<double>(std::sqrt(2.0) * normal(rng), 0.0)
                     : std::complex<double>(normal(rng), normal(rng));
      }
      for (int i = 0; i < M; ++i) {
        std::complex<double> acc = 0.0;
        for (int j = 0; j < M; ++j) acc += mixing[k](j, i) * N[static_cast<std::size_t>(j)];
        X[static_cast<std::size_t>(i)][k] = std::complex<float>(acc);
      }
    }
    for (int i = 0; i < M; ++i) {
      fft.Inverse(X[static_cast<std::size_t>(i)].data(), time.data());
      segment.row(i) = Eigen::Map<const Eigen::RowVectorXf>(time.data(), K) / static_cast<float>(K);
    }
    // equal-power fade-in over the overlap with the previous segment, fade-out over the next
    for (int n = 0; n < K && start + n < num_frames; ++n) {
      double g = 1.0;
      if (start > 0 && n < fade) g = std::sin(0.5 * std::numbers::pi * (n + 0.5) / fade);
      if (n >= K - fade) g *= std::cos(0.5 * std::numbers::pi * (n - (K - fade) + 0.5) / fade);
      out.col(start + n) += static_cast<float>(g) * segment.col(n);
    }
  }
  return {.sample_rate_hz = options.fs_hz, .samples = static_cast<float>(options.rms) * out};
}

}  // namespace doaslam::sim
