// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>

#include "doaslam/audio/audio_signal.hpp"

namespace doaslam::dataset {

/// Header facts of a sound file, read without loading the samples.
struct WavInfo {
  double sample_rate_hz = 0.0;
  int channels = 0;
  long long frames = 0;
};

/// Opens any file libsndfile reads; throws IoError if it cannot, InputError if it has no samples.
WavInfo ProbeWav(const std::filesystem::path& file);

/// Reads all samples as float in [-1, 1] (integer PCM is scaled by libsndfile).
AudioSignal ReadWav(const std::filesystem::path& file);

/// Writes a 32-bit float WAV (one channel per row of `signal.samples`), atomically.
void WriteWav(const std::filesystem::path& file, const AudioSignal& signal);

/// audio.txt: "timestamp_of_first_sample sample_rate_hz" (one data line).
struct AudioStamp {
  double t_first_sample_s = 0.0;
  double sample_rate_hz = 16000.0;
  bool operator==(const AudioStamp&) const = default;
};
AudioStamp ReadAudioStamp(const std::filesystem::path& file);
void WriteAudioStamp(const std::filesystem::path& file, const AudioStamp& stamp);

}  // namespace doaslam::dataset
