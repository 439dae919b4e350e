// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Seeded test signals, a plain convolution and spectral probes for the acoustics references.
#pragma once

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <Eigen/Core>

namespace doaslam::sim::testing {

/// n samples of unit-variance Gaussian white noise, seeded.
inline Eigen::VectorXf WhiteNoise(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  Eigen::VectorXf x(n);
  for (auto& v : x) v = g(rng);
  return x;
}

/// Full linear convolution of x with every row of h, in double precision: one row per row of h,
/// x.size() + h.cols() − 1 samples.
inline Eigen::MatrixXd Convolve(const Eigen::MatrixXf& h, const Eigen::VectorXf& x) {
  const Eigen::Index N = h.cols(), len = x.size() + N - 1;
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(h.rows(), len);
  for (Eigen::Index m = 0; m < h.rows(); ++m) {
    for (Eigen::Index n = 0; n < N; ++n) {
      const double tap = h(m, n);
      if (tap == 0.0) continue;
      y.row(m).segment(n, x.size()) += tap * x.cast<double>().transpose();
    }
  }
  return y;
}

/// |Σ w[i]·x[i]·e^{−2πi·f·i/fs}|: the DTFT magnitude at f_hz of x under a Hann window w spanning
/// all of x. A sine of amplitude A at f_hz over n samples gives A·n/4.
inline double HannDtftMagnitude(const Eigen::Ref<const Eigen::VectorXf>& x, double f_hz,
                                double fs_hz) {
  std::complex<double> acc = 0.0;
  const auto n = static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / n);
    acc += w * static_cast<double>(x(i)) *
           std::polar(1.0, -2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz);
  }
  return std::abs(acc);
}

/// Maximiser of a unimodal f on [lo, hi] by golden-section search (`iterations` shrinks of 0.618).
template <typename F>
double GoldenSectionMax(F&& f, double lo, double hi, int iterations) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < iterations; ++it) {
    const double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
    if (f(c) > f(d)) {
      hi = d;
    } else {
      lo = c;
    }
  }
  return 0.5 * (lo + hi);
}

/// Schroeder backward integration of an energy sequence, line fit from -5 to -25 dB (T20),
/// extrapolated to -60 dB: T = -60 / slope, seconds.
inline double SchroederT60_s(const Eigen::VectorXd& energy, double fs_hz) {
  Eigen::VectorXd edc(energy.size());
  double acc = 0.0;
  for (Eigen::Index n = energy.size() - 1; n >= 0; --n) edc(n) = (acc += energy(n));
  double st = 0, sy = 0, stt = 0, sty = 0, count = 0;
  for (Eigen::Index n = 0; n < edc.size(); ++n) {
    const double db = 10.0 * std::log10(edc(n) / edc(0));
    if (db > -5.0 || db < -25.0) continue;
    const double t = static_cast<double>(n) / fs_hz;
    st += t, sy += db, stt += t * t, sty += t * db, ++count;
  }
  const double slope = (count * sty - st * sy) / (count * stt - st * st);
  return -60.0 / slope;
}

}  // namespace doaslam::sim::testing
