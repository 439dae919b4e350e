// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/audio/real_fft.hpp"

#include <algorithm>
#include <mutex>
#include <string>

#include <fftw3.h>

#include "doaslam/error.hpp"

namespace doaslam {

namespace {
// FFTW's planner keeps global state; only plan creation and destruction need this lock.
std::mutex& PlannerMutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

struct RealFft::Plans {
  float* time = nullptr;
  fftwf_complex* freq = nullptr;
  fftwf_plan forward = nullptr;
  fftwf_plan inverse = nullptr;

  explicit Plans(int n) {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    time = fftwf_alloc_real(static_cast<std::size_t>(n));
    freq = fftwf_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    forward = fftwf_plan_dft_r2c_1d(n, time, freq, FFTW_ESTIMATE);
    inverse = fftwf_plan_dft_c2r_1d(n, freq, time, FFTW_ESTIMATE);
  }
  ~Plans() {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftwf_destroy_plan(forward);
    fftwf_destroy_plan(inverse);
    fftwf_free(time);
    fftwf_free(freq);
  }
};

RealFft::RealFft(int n) : n_(n) {
  if (n < 2) throw ConfigError("RealFft: n = " + std::to_string(n) + "; violated: n >= 2");
  plans_ = std::make_unique<Plans>(n);
}

RealFft::~RealFft() = default;
RealFft::RealFft(RealFft&&) noexcept = default;
RealFft& RealFft::operator=(RealFft&&) noexcept = default;

void RealFft::Forward(const float* in, std::complex<float>* out) {
  std::copy(in, in + n_, plans_->time);
  fftwf_execute(plans_->forward);
  const auto* freq = reinterpret_cast<const std::complex<float>*>(plans_->freq);
  std::copy(freq, freq + NumBins(), out);
}

void RealFft::Inverse(const std::complex<float>* in, float* out) {
  // c2r destroys its input, so it always works on the scratch copy
  std::copy(in, in + NumBins(), reinterpret_cast<std::complex<float>*>(plans_->freq));
  fftwf_execute(plans_->inverse);
  std::copy(plans_->time, plans_->time + n_, out);
}

}  // namespace doaslam
