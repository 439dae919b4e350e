// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Free-field multichannel synthesiser for DOA tests: far-field plane waves with fractional delays
// (windowed-sinc interpolation), turn-taking noise sources and white sensor noise at a given SNR.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "doaslam/audio/array_geometry.hpp"

namespace doaslam::test {

/// A far-field source: azimuth as a function of time and a mono signal at fs.
struct SynthSource {
  std::function<double(double)> azimuth_rad_at;  // t_s -> azimuth (array frame)
  Eigen::VectorXf signal;                        // mono source samples
};

/// Conversation-like white-noise sources: turns of 0.3-0.6 s taken in random order (never the
/// same source twice in a row), each starting 0.1 s before to 0.2 s after the previous one ends,
/// after `silent_s`; unit RMS while on.
inline std::vector<Eigen::VectorXf> TurnTakingNoise(int num_sources, Eigen::Index num_samples,
                                                    double fs_hz, double silent_s, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<double> turn_s(0.3, 0.6), gap_s(-0.1, 0.2);
  std::uniform_int_distribution<int> pick(1, std::max(1, num_sources - 1));
  std::vector<Eigen::VectorXf> s(static_cast<std::size_t>(num_sources),
                                 Eigen::VectorXf::Zero(num_samples));
  double t = silent_s;
  int who = 0;
  while (t * fs_hz < static_cast<double>(num_samples)) {
    const auto begin = static_cast<Eigen::Index>(t * fs_hz);
    const double end_s = t + turn_s(rng);
    const auto end = std::min(num_samples, static_cast<Eigen::Index>(end_s * fs_hz));
    for (Eigen::Index i = begin; i < end; ++i) s[static_cast<std::size_t>(who)][i] = gauss(rng);
    t = end_s + gap_s(rng);
    who = num_sources > 1 ? (who + pick(rng)) % num_sources : 0;
  }
  return s;
}

/// Continuous white noise after `silent_s`, unit RMS.
inline Eigen::VectorXf SteadyNoise(Eigen::Index num_samples, double fs_hz, double silent_s,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  Eigen::VectorXf s = Eigen::VectorXf::Zero(num_samples);
  for (auto i = static_cast<Eigen::Index>(silent_s * fs_hz); i < num_samples; ++i)
    s[i] = gauss(rng);
  return s;
}

/// M x n microphone signals: x_m(t) = sum_sources s(t - t_m(theta(t))) + noise, with
/// t_m = -(p_m . u) / c, u = (cos theta, sin theta, 0), delays by a Hann-windowed sinc of 33 taps.
/// Sensor noise is white with RMS = 10^(-snr_db/20) (unit-RMS sources give that SNR per source).
inline Eigen::MatrixXf SynthesizeFreeField(const ArrayGeometry& array,
                                           const std::vector<SynthSource>& sources, double fs_hz,
                                           double snr_db, unsigned seed, double c_mps = 343.0) {
  const Eigen::Index n = sources.empty() ? 0 : sources.front().signal.size();
  const int m = array.NumMics();
  constexpr int kHalf = 16;
  Eigen::MatrixXf x = Eigen::MatrixXf::Zero(m, n);
  for (const auto& src : sources) {
    for (Eigen::Index t = 0; t < n; ++t) {
      const double theta = src.azimuth_rad_at(static_cast<double>(t) / fs_hz);
      const Eigen::Vector3d u(std::cos(theta), std::sin(theta), 0.0);
      for (int mic = 0; mic < m; ++mic) {
        // sample at fractional time t - delay
        const double pos =
            static_cast<double>(t) + array.mic_positions_m.col(mic).dot(u) / c_mps * fs_hz;
        const auto base = static_cast<Eigen::Index>(std::floor(pos));
        double acc = 0.0;
        for (Eigen::Index k = base - kHalf + 1; k <= base + kHalf; ++k) {
          if (k < 0 || k >= n || src.signal[k] == 0.0f) continue;
          const double d = pos - static_cast<double>(k);
          const double sinc =
              std::abs(d) < 1e-9 ? 1.0 : std::sin(std::numbers::pi * d) / (std::numbers::pi * d);
          const double hann = 0.5 + 0.5 * std::cos(std::numbers::pi * d / (kHalf + 1));
          acc += src.signal[k] * sinc * hann;
        }
        x(mic, t) += static_cast<float>(acc);
      }
    }
  }
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss(0.0f, static_cast<float>(std::pow(10.0, -snr_db / 20.0)));
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += gauss(rng);
  return x;
}

/// Degrees to radians.
inline double Deg(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace doaslam::test
