// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/array_synthesis.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/sim/rir.hpp"

namespace doaslam::sim {
namespace {

Trajectory Static(const Eigen::Vector3d& p) {
  StampedPose pose;
  pose.world_from_body.translation() = p;
  return {pose};
}

// Constant velocity from `from` at t = 0 to `to` at t = duration_s.
Trajectory Line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration_s) {
  Trajectory t(2);
  t[0].world_from_body.translation() = from;
  t[1].t_s = duration_s;
  t[1].world_from_body.translation() = to;
  return t;
}

ArrayGeometry TwoMicArray() {
  ArrayGeometry array{.name = "pair", .mic_positions_m = Eigen::Matrix3Xd(3, 2)};
  array.mic_positions_m << 0.0, 0.0, 0.02, -0.02, 0.0, 0.0;
  return array;
}

Eigen::VectorXf Tone(double f_hz, double fs_hz, Eigen::Index n) {
  Eigen::VectorXf x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = static_cast<float>(
        std::sin(2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz));
  }
  return x;
}

Eigen::VectorXf WhiteNoise(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  Eigen::VectorXf x(n);
  for (auto& v : x) v = g(rng);
  return x;
}

// |Σ w[n]·y[n]·e^{−iωn}| over y[begin, end) with a Hann window w.
double WindowedDtft(const Eigen::RowVectorXf& y, Eigen::Index begin, Eigen::Index end, double f_hz,
                    double fs_hz) {
  std::complex<double> acc = 0.0;
  const auto len = static_cast<double>(end - begin);
  for (Eigen::Index n = begin; n < end; ++n) {
    const double w =
        0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(n - begin) / len);
    acc += w * static_cast<double>(y(n)) *
           std::polar(1.0, -2.0 * std::numbers::pi * f_hz * static_cast<double>(n) / fs_hz);
  }
  return std::abs(acc);
}

// Frequency of the strongest component in [lo, hi] by golden-section search of the windowed DTFT.
double PeakFrequency(const Eigen::RowVectorXf& y, Eigen::Index begin, Eigen::Index end,
                     double fs_hz, double lo, double hi) {
  // coarse grid first, then refine around the best grid point
  double best = lo, best_v = -1.0;
  for (double f = lo; f <= hi; f += 0.5) {
    const double v = WindowedDtft(y, begin, end, f, fs_hz);
    if (v > best_v) best_v = v, best = f;
  }
  double a = best - 0.5, b = best + 0.5;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 40; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (WindowedDtft(y, begin, end, c, fs_hz) > WindowedDtft(y, begin, end, d, fs_hz)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

// A static scene must equal the convolution of the source with the full static RIR: the split
// into direct path, per-block early part and late keyframes is exact when nothing moves. The
// high-pass is off in both, since a high-passed RIR cut at N samples loses the filter's tail.
TEST(ArraySynthesis, StaticSceneEqualsRirConvolution) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.2, room.c_mps);
  const double fs = 8000.0;
  const int N = 1600;
  const Eigen::Vector3d src(1.1, 0.9, 1.4), centre(2.9, 2.2, 0.7);
  const Eigen::VectorXf x = WhiteNoise(6000, 3);
  const SynthesisOptions options{.fs_hz = fs,
                                 .late_update_s = 0.1,
                                 .late_samples = N,
                                 .late_sinc_taps = 0,
                                 .direct_sinc_taps = SincTaps(fs),
                                 .highpass = false};
  const AudioSignal y =
      SynthesizeArray(room, TwoMicArray(), Static(centre), {{x, Static(src)}}, 0.0, 6000, options);
  const Eigen::Matrix3Xd mics = TwoMicArray().mic_positions_m.colwise() + centre;
  const Eigen::MatrixXf h =
      ComputeRir(room, src, mics, {.fs_hz = fs, .num_samples = N, .highpass = false});
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(2, 6000);
  for (int m = 0; m < 2; ++m) {
    for (Eigen::Index n = 0; n < 6000; ++n) {
      for (Eigen::Index k = std::max<Eigen::Index>(0, n - N + 1); k <= n; ++k) {
        ref(m, n) += static_cast<double>(x(k)) * h(m, n - k);
      }
    }
  }
  EXPECT_LT((y.samples.cast<double>() - ref).norm() / ref.norm(), 1e-5);
}

// A 1 kHz tone on a source approaching a microphone at 10 m/s is heard at f·c/(c − v); a microphone
// approaching a static source hears f·(c + v)/c. Tolerance: 1 % of the shift (acoustics.md §5.2).
TEST(ArraySynthesis, DopplerShiftOfConstantSpeedMotion) {
  ShoeboxRoom room{.size_m = {30.0, 10.0, 10.0}};
  room.beta.fill(0.0);
  const double fs = 16000.0, f0 = 1000.0, v = 10.0, c = room.c_mps;
  const SynthesisOptions options{
      .fs_hz = fs, .early_max_order = 0, .late_reverb = false, .highpass = false};
  const Eigen::VectorXf x = Tone(f0, fs, 32000);
  const Eigen::Vector3d mic_pos(28.0, 5.0, 5.0);
  const AudioSignal moving_source =
      SynthesizeArray(room, TwoMicArray(), Static(mic_pos),
                      {{x, Line({2.0, 5.0, 5.0}, {22.0, 5.0, 5.0}, 2.0)}}, 0.0, 32000, options);
  const double f_source = PeakFrequency(moving_source.samples.row(0), 4000, 24000, fs, f0, f0 + 60);
  const double expected_source = f0 * c / (c - v);
  EXPECT_NEAR(f_source - f0, expected_source - f0, 0.01 * (expected_source - f0));

  const AudioSignal moving_array =
      SynthesizeArray(room, TwoMicArray(), Line({28.0, 5.0, 5.0}, {8.0, 5.0, 5.0}, 2.0),
                      {{x, Static({2.0, 5.0, 5.0})}}, 0.0, 32000, options);
  const double f_array = PeakFrequency(moving_array.samples.row(0), 4000, 24000, fs, f0, f0 + 60);
  const double expected_array = f0 * (c + v) / c;
  EXPECT_NEAR(f_array - f0, expected_array - f0, 0.01 * (expected_array - f0));
}

// A tone on a source moving at 1 m/s through a reverberant room: block switching would spread
// broadband clicks; the overlap-add blend keeps the energy more than 300 Hz from the tone 60 dB
// below the tone.
TEST(ArraySynthesis, MovingSourceHasNoClicks) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.2, room.c_mps);
  const double fs = 16000.0, f0 = 500.0;
  const Eigen::Index n = 24000;
  const AudioSignal y =
      SynthesizeArray(room, TwoMicArray(), Static({2.9, 2.2, 1.2}),
                      {{Tone(f0, fs, n), Line({0.8, 0.8, 1.4}, {2.3, 0.8, 1.4}, 1.5)}}, 0.0, n,
                      {.fs_hz = fs, .highpass = false});
  const Eigen::Index begin = 4000, end = n;
  double tone = 0.0, far = 0.0;
  for (double f = 100.0; f < 0.5 * fs - 100.0; f += 5.0) {
    const double p = std::pow(WindowedDtft(y.samples.row(1), begin, end, f, fs), 2);
    (std::abs(f - f0) <= 300.0 ? tone : far) += p;
  }
  EXPECT_LT(10.0 * std::log10(far / tone), -60.0);
}

// Identical inputs give bit-identical output, with one or two workers.
TEST(ArraySynthesis, Deterministic) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.15, room.c_mps);
  const std::vector<SoundSource> sources{
      {WhiteNoise(4000, 1), Line({0.8, 0.8, 1.4}, {1.8, 0.9, 1.4}, 0.5)},
      {WhiteNoise(4000, 2), Static({3.0, 0.5, 1.0})}};
  const Trajectory array = Line({2.9, 2.2, 1.2}, {2.7, 2.4, 1.2}, 0.5);
  for (int threads : {1, 2}) {
    const SynthesisOptions o{.fs_hz = 8000.0, .num_threads = threads};
    const AudioSignal a = SynthesizeArray(room, TwoMicArray(), array, sources, 0.0, 4000, o);
    const AudioSignal b = SynthesizeArray(room, TwoMicArray(), array, sources, 0.0, 4000, o);
    EXPECT_TRUE(a.samples == b.samples) << threads << " thread(s)";
  }
}

void ExpectInputError(const auto& call, const std::string& needle) {
  try {
    call();
    FAIL() << "expected InputError naming '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ArraySynthesis, BadInputNamesWhatAndWhere) {
  const ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  const SynthesisOptions o{.fs_hz = 8000.0};
  const Trajectory array = Static({2.9, 2.2, 1.2});
  const Eigen::VectorXf x = WhiteNoise(800, 1);
  ExpectInputError(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array, {{x, {}}}, 0.0, 800, o);
      },
      "source 0 trajectory is empty");
  ExpectInputError([&] { SynthesizeArray(room, TwoMicArray(), {}, {}, 0.0, 800, o); },
                   "array trajectory is empty");
  Trajectory back = Line({1.0, 1.0, 1.0}, {1.5, 1.0, 1.0}, 1.0);
  back[1].t_s = 0.0;
  ExpectInputError(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array, {{x, back}}, 0.0, 800, o);
      },
      "t_s = 0 at pose 1");
  Eigen::VectorXf bad = x;
  bad(17) = std::numeric_limits<float>::quiet_NaN();
  ExpectInputError(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array,
                        {{x, Static({1, 1, 1})}, {bad, Static({1, 1, 1})}}, 0.0, 800, o);
      },
      "source 1 signal: sample 17");
  ExpectInputError(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array, {{x, Line({1, 1, 1}, {5, 1, 1}, 0.1)}}, 0.0,
                        800, o);
      },
      "source = (");
  EXPECT_THROW(SynthesizeArray(room, TwoMicArray(), array, {}, 0.0, 800, {.fs_hz = 0.0}),
               ConfigError);
}

}  // namespace
}  // namespace doaslam::sim
