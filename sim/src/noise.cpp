// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/noise.hpp"

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/audio/real_fft.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/error.hpp"

namespace doaslam::sim {

Eigen::VectorXf WhiteNoise(Eigen::Index num_samples, std::uint64_t seed, double rms) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, rms);
  Eigen::VectorXf x(num_samples);
  for (auto& v : x) v = static_cast<float>(normal(rng));
  return x;
}

Eigen::VectorXf PinkNoise(Eigen::Index num_samples, std::uint64_t seed, double rms) {
  if (num_samples < 2) return Eigen::VectorXf::Zero(num_samples);
  // even FFT length covering the signal; power ∝ 1/f, so amplitude ∝ 1/√k
  const int n = static_cast<int>(num_samples + (num_samples % 2));
  Eigen::VectorXf white = WhiteNoise(n, seed);
  RealFft fft(n);
  std::vector<std::complex<float>> X(static_cast<std::size_t>(fft.NumBins()));
  fft.Forward(white.data(), X.data());
  X[0] = 0.0f;
  for (std::size_t k = 1; k < X.size(); ++k) X[k] /= std::sqrt(static_cast<float>(k));
  Eigen::VectorXf pink(n);
  fft.Inverse(X.data(), pink.data());
  Eigen::VectorXf out = pink.head(num_samples);
  const double current =
      std::sqrt(out.cast<double>().squaredNorm() / static_cast<double>(num_samples));
  if (current > 0.0) out *= static_cast<float>(rms / current);
  return out;
}

Eigen::VectorXf SourceSignalFromWav(const std::filesystem::path& file, double fs_hz) {
  if (!(std::isfinite(fs_hz) && fs_hz > 0.0)) {
    throw InputError("fs_hz = " + ::doaslam::detail::ValueToString(fs_hz) +
                     "; violated: fs_hz > 0");
  }
  AudioSignal signal = dataset::ReadWav(file);
  if (signal.sample_rate_hz != fs_hz) signal = Resample(signal, fs_hz);
  return signal.samples.colwise().mean().transpose();
}

}  // namespace doaslam::sim
