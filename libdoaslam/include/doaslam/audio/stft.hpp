// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "doaslam/audio/real_fft.hpp"

namespace doaslam {

/// Analysis-only STFT of the DOA front end (ALGORITHMS.md §1): Hamming window, plain FFT.
struct StftOptions {
  double sample_rate_hz = 16000.0;  // input rate; 16 kHz with 256/128 gives 125 frames/s
  int frame_samples = 256;          // window and FFT length N, samples (even)
  int hop_samples = 128;            // hop H between frames, samples
  int first_bin = 1;                // lowest 0-based bin kept (never DC)
  int last_bin = 63;                // highest 0-based bin kept, inclusive (< N/2, never Nyquist)

  int NumBins() const { return last_bin - first_bin + 1; }
  double BinFrequency_hz(int k) const { return k * sample_rate_hz / frame_samples; }
  /// Throws ConfigError naming the field that breaks a constraint.
  void Validate() const;
};

/// Streaming multichannel STFT. Push() takes M x n samples (any n, including 0) and calls
/// on_frame(spectrum, t_s) for each completed frame: spectrum is M x NumBins() (bins first_bin..
/// last_bin), t_s the frame centre in seconds after the first pushed sample. Frame t covers samples
/// [t*H, t*H + N). No heap allocation after construction.
class Stft {
 public:
  Stft(int num_channels, const StftOptions& options);  // num_channels >= 1

  const StftOptions& Options() const { return options_; }
  int NumChannels() const { return static_cast<int>(ring_.rows()); }
  long long NumFrames() const { return num_frames_; }

  template <typename OnFrame>
  void Push(const Eigen::Ref<const Eigen::MatrixXf>& samples, OnFrame&& on_frame) {
    for (Eigen::Index j = 0; j < samples.cols(); ++j) {
      ring_.col(write_pos_) = samples.col(j);
      write_pos_ = (write_pos_ + 1) % options_.frame_samples;
      ++num_samples_;
      if (num_samples_ >= options_.frame_samples && --until_next_frame_ == 0) {
        until_next_frame_ = options_.hop_samples;
        ComputeFrame();
        on_frame(static_cast<const Eigen::MatrixXcf&>(spectrum_), FrameCentre_s(num_frames_));
        ++num_frames_;
      }
    }
  }

  /// Centre of frame t in seconds after the first sample: (t*H + N/2) / fs.
  double FrameCentre_s(long long t) const;

 private:
  void ComputeFrame();

  StftOptions options_;
  RealFft fft_;
  Eigen::MatrixXf ring_;                   // M x N, column write_pos_ is the oldest sample
  Eigen::VectorXf window_;                 // Hamming, N
  std::vector<float> frame_;               // windowed samples of one channel, N
  std::vector<std::complex<float>> bins_;  // N/2 + 1
  Eigen::MatrixXcf spectrum_;              // M x NumBins()
  int write_pos_ = 0;
  int until_next_frame_ = 1;
  long long num_samples_ = 0;
  long long num_frames_ = 0;
};

}  // namespace doaslam
