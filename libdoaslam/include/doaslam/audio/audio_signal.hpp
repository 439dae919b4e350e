// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <Eigen/Core>

namespace doaslam {

/// Sample rates the toolkit takes: from the 250 Hz at which the simulator's 8 ms windowed sinc
/// keeps two taps (ALGORITHMS.md §7.2) to 384 kHz, the highest rate of audio interfaces.
inline constexpr double kMinSampleRate_hz = 250.0;
inline constexpr double kMaxSampleRate_hz = 384000.0;

/// Multichannel audio. `samples` is channels x frames, column-major, so its memory is interleaved
/// (frame 0 of every channel, then frame 1, ...), the layout libsndfile and libsamplerate use.
struct AudioSignal {
  double sample_rate_hz = 16000.0;  // samples per second per channel
  Eigen::MatrixXf samples;          // channels x frames, full scale = 1.0

  int NumChannels() const { return static_cast<int>(samples.rows()); }
  Eigen::Index NumFrames() const { return samples.cols(); }
  double Duration_s() const { return static_cast<double>(samples.cols()) / sample_rate_hz; }
};

/// Converts `in` to `target_rate_hz` with libsamplerate's best sinc converter.
/// Throws InputError for a non-positive or non-finite rate, a conversion by more than a factor of
/// 256 either way (libsamplerate's limit) or an empty signal.
AudioSignal Resample(const AudioSignal& in, double target_rate_hz);

}  // namespace doaslam
