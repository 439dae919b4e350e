// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/audio/stft.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"

namespace doaslam {

void StftOptions::Validate() const {
  const char* owner = "StftOptions";
  DOASLAM_CHECK_RANGE(owner, sample_rate_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  DOASLAM_CHECK_OPTION(owner, frame_samples,
                       frame_samples >= 4 && frame_samples <= 65536 && frame_samples % 2 == 0);
  DOASLAM_CHECK_RANGE(owner, hop_samples, 1, frame_samples);
  DOASLAM_CHECK_OPTION(owner, first_bin, first_bin >= 1);
  DOASLAM_CHECK_OPTION(owner, last_bin, last_bin >= first_bin && last_bin < frame_samples / 2);
}

Stft::Stft(int num_channels, const StftOptions& options)
    : options_((options.Validate(), options)), fft_(options.frame_samples) {
  if (num_channels < 1) {
    throw InputError("Stft: " + std::to_string(num_channels) + " channels; at least 1 is needed");
  }
  const int n = options_.frame_samples;
  ring_ = Eigen::MatrixXf::Zero(num_channels, n);
  // symmetric Hamming window, as MATLAB's hamming(N)
  window_.resize(n);
  for (int i = 0; i < n; ++i) {
    window_[i] = static_cast<float>(0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (n - 1)));
  }
  frame_.resize(static_cast<std::size_t>(n));
  bins_.resize(static_cast<std::size_t>(fft_.NumBins()));
  spectrum_ = Eigen::MatrixXcf::Zero(num_channels, options_.NumBins());
}

double Stft::FrameCentre_s(long long t) const {
  return (static_cast<double>(t) * options_.hop_samples + 0.5 * options_.frame_samples) /
         options_.sample_rate_hz;
}

void Stft::ComputeFrame() {
  const int n = options_.frame_samples;
  for (Eigen::Index m = 0; m < ring_.rows(); ++m) {
    // oldest sample first: the ring's write position holds the oldest column
    for (int i = 0; i < n; ++i) {
      frame_[static_cast<std::size_t>(i)] = window_[i] * ring_(m, (write_pos_ + i) % n);
    }
    fft_.Forward(frame_.data(), bins_.data());
    for (int k = 0; k < options_.NumBins(); ++k) {
      spectrum_(m, k) = bins_[static_cast<std::size_t>(options_.first_bin + k)];
    }
  }
}

}  // namespace doaslam
