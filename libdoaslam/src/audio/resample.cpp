// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include <cmath>
#include <string>

#include <samplerate.h>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"

namespace doaslam {

AudioSignal Resample(const AudioSignal& in, double target_rate_hz) {
  if (!std::isfinite(target_rate_hz) || target_rate_hz <= 0.0) {
    throw InputError("Resample: target_rate_hz = " + detail::ValueToString(target_rate_hz) +
                     "; expected a positive rate");
  }
  if (!std::isfinite(in.sample_rate_hz) || in.sample_rate_hz <= 0.0) {
    throw InputError("Resample: input sample_rate_hz = " +
                     detail::ValueToString(in.sample_rate_hz) +
                     "; expected a positive rate");
  }
  // libsamplerate converts by a factor of at most 256 either way
  const double ratio = target_rate_hz / in.sample_rate_hz;
  if (!(ratio >= 1.0 / 256.0 && ratio <= 256.0)) {
    throw InputError("Resample: " + detail::ValueToString(in.sample_rate_hz) + " Hz to " +
                     detail::ValueToString(target_rate_hz) +
                     " Hz is a factor beyond 256, the most libsamplerate converts by");
  }
  if (in.NumFrames() == 0 || in.NumChannels() == 0) {
    throw InputError("Resample: the input signal is empty");
  }
  if (target_rate_hz == in.sample_rate_hz) return in;

  const auto out_frames = static_cast<Eigen::Index>(std::ceil(static_cast<double>(in.NumFrames()) * ratio));
  AudioSignal out{.sample_rate_hz = target_rate_hz,
                  .samples = Eigen::MatrixXf::Zero(in.NumChannels(), out_frames + 1)};
  SRC_DATA data{};
  data.data_in = in.samples.data();
  data.input_frames = static_cast<long>(in.NumFrames());
  data.data_out = out.samples.data();
  data.output_frames = static_cast<long>(out.samples.cols());
  data.src_ratio = ratio;
  data.end_of_input = 1;
  const int err = src_simple(&data, SRC_SINC_BEST_QUALITY, in.NumChannels());
  if (err != 0) {
    throw InputError(std::string("Resample: libsamplerate failed: ") + src_strerror(err));
  }
  out.samples.conservativeResize(Eigen::NoChange, data.output_frames_gen);
  return out;
}

}  // namespace doaslam
