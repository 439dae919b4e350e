// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <complex>
#include <memory>

namespace doaslam {

/// Real-to-complex FFT of a fixed size n with FFTW3 (single precision), plans made once.
/// Forward: X[k] = sum_t x[t] e^{-2 pi i k t / n}, k = 0..n/2 (n/2 + 1 bins).
/// Inverse: x[t] = sum_k X[k] e^{+2 pi i k t / n} over the full Hermitian spectrum, *unscaled*
/// (divide by n for a round trip), as FFTW defines it.
/// Plan creation is serialised internally (FFTW's planner is not thread-safe); execution is
/// thread-safe across instances. An instance is not shareable between threads.
class RealFft {
 public:
  explicit RealFft(int n);  // n >= 2; throws ConfigError otherwise
  ~RealFft();
  RealFft(RealFft&&) noexcept;
  RealFft& operator=(RealFft&&) noexcept;
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int Size() const { return n_; }
  int NumBins() const { return n_ / 2 + 1; }

  /// in: n samples; out: n/2 + 1 bins. Buffers may be any memory (copied through aligned scratch).
  void Forward(const float* in, std::complex<float>* out);
  /// in: n/2 + 1 bins; out: n samples (unscaled).
  void Inverse(const std::complex<float>* in, float* out);

 private:
  struct Plans;
  int n_ = 0;
  std::unique_ptr<Plans> plans_;
};

}  // namespace doaslam
