// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

// Amplitude of a tone at f_hz in x (single-bin DFT projection over the middle of the signal).
double ToneAmplitude(const Eigen::RowVectorXf& x, double fs_hz, double f_hz) {
  std::complex<double> acc = 0.0;
  const Eigen::Index begin = x.size() / 4, end = 3 * x.size() / 4;
  for (Eigen::Index t = begin; t < end; ++t) {
    acc += static_cast<double>(x(t)) * std::polar(1.0, -2.0 * std::numbers::pi * f_hz * static_cast<double>(t) / fs_hz);
  }
  return 2.0 * std::abs(acc) / static_cast<double>(end - begin);
}

// 48 kHz -> 16 kHz keeps a 1 kHz tone's amplitude and frequency, gives a third of the samples,
// and removes a 12 kHz tone that lies above the new Nyquist frequency.
TEST(Resample, DecimatesWithoutAliasing) {
  AudioSignal in{.sample_rate_hz = 48000.0, .samples = Eigen::MatrixXf(2, 48000)};
  for (Eigen::Index t = 0; t < in.NumFrames(); ++t) {
    const double ts = static_cast<double>(t) / 48000.0;
    in.samples(0, t) = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 1000.0 * ts));
    in.samples(1, t) = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 12000.0 * ts));
  }
  const AudioSignal out = Resample(in, 16000.0);
  EXPECT_EQ(out.sample_rate_hz, 16000.0);
  EXPECT_EQ(out.NumChannels(), 2);
  EXPECT_NEAR(static_cast<double>(out.NumFrames()), 16000.0, 2.0);
  EXPECT_NEAR(ToneAmplitude(out.samples.row(0), 16000.0, 1000.0), 0.5, 0.005);
  // a 12 kHz tone would alias to 4 kHz at 16 kHz; the converter's low-pass must remove it
  EXPECT_LT(ToneAmplitude(out.samples.row(1), 16000.0, 4000.0), 1e-3);
  // away from the abrupt start and end of the tone, nothing of it is left
  const Eigen::Index n = out.NumFrames();
  EXPECT_LT(out.samples.row(1).segment(n / 4, n / 2).cwiseAbs().maxCoeff(), 0.01);
}

TEST(Resample, RejectsBadRatesAndEmptySignals) {
  AudioSignal in{.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf::Zero(1, 10)};
  ExpectErrorContaining<InputError>([&] { Resample(in, 0.0); },
                                    {"Resample: target_rate_hz = 0;", "expected a positive rate"});
  ExpectErrorContaining<InputError>([&] { Resample(in, std::nan("")); },
                                    {"Resample: target_rate_hz = nan", "expected a positive rate"});
  // libsamplerate's limit, named with both rates (its own message names neither)
  ExpectErrorContaining<InputError>(
      [&] { Resample(in, 16000.0 / 257.0); },
      {"Resample: 16000 Hz to 62.2568 Hz is a factor beyond 256, the most libsamplerate converts "
       "by"});
  EXPECT_EQ(Resample(in, 16000.0 / 250.0).sample_rate_hz, 64.0);
  AudioSignal empty{.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf(1, 0)};
  ExpectErrorContaining<InputError>([&] { Resample(empty, 8000.0); },
                                    {"Resample: the input signal is empty"});
}

}  // namespace
}  // namespace doaslam
