// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/array_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/rir.hpp"
#include "doaslam/sim/trajectory_sampling.hpp"
#include "sim/gcc_phat.hpp"
#include "sim/test_signals.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;
using testing::Convolve;
using testing::GoldenSectionMax;
using testing::HannDtftMagnitude;
using testing::WhiteNoise;

// Rotation about the vertical axis.
Eigen::Matrix3d Yaw(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Trajectory Static(const Eigen::Vector3d& p, double yaw_rad = 0.0) {
  StampedPose pose;
  pose.world_from_body.translation() = p;
  pose.world_from_body.linear() = Yaw(yaw_rad);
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

// Frequency of the strongest component in [lo, hi] of y[begin, end), Hann-windowed: a 0.5 Hz grid
// finds the peak's lobe, golden-section search refines within it.
double PeakFrequency(const Eigen::RowVectorXf& y, Eigen::Index begin, Eigen::Index end,
                     double fs_hz, double lo, double hi) {
  const Eigen::VectorXf part = y.segment(begin, end - begin).transpose();
  const auto magnitude = [&](double f) { return HannDtftMagnitude(part, f, fs_hz); };
  double best = lo, best_v = -1.0;
  for (double f = lo; f <= hi; f += 0.5) {
    const double v = magnitude(f);
    if (v > best_v) best_v = v, best = f;
  }
  return GoldenSectionMax(magnitude, best - 0.5, best + 0.5, 40);
}

// A static scene must equal the convolution of the source with the full static RIR: the split
// into direct path, per-block early part and late keyframes is exact when nothing moves. The
// high-pass is off in both, since a high-passed RIR cut at N samples loses the filter's tail. With
// a directional pattern, the array yaw turns the look direction: azimuth in the room frame =
// azimuth in the array frame + yaw.
TEST(ArraySynthesis, StaticSceneEqualsRirConvolution) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.2, room.c_mps);
  const double fs = 8000.0;
  const int N = 1600;
  const Eigen::Vector3d src(1.1, 0.9, 1.4), centre(2.9, 2.2, 0.7);
  const Eigen::VectorXf x = WhiteNoise(6000, 3);
  struct Case {
    MicType type;
    double yaw_rad, azimuth_rad, elevation_rad;
  };
  for (const Case& c : {Case{MicType::kOmni, 0.0, 0.0, 0.0},
                        Case{MicType::kCardioid, 2.0, 0.7, -0.3},
                        Case{MicType::kHypercardioid, -1.0, 3.0, 0.4}}) {
    const SynthesisOptions options{.fs_hz = fs,
                                   .late_update_s = 0.1,
                                   .late_samples = N,
                                   .late_sinc_taps = 0,
                                   .direct_sinc_taps = SincTaps(fs),
                                   .highpass = false,
                                   .mic_type = c.type,
                                   .mic_azimuth_rad = c.azimuth_rad,
                                   .mic_elevation_rad = c.elevation_rad};
    const AudioSignal y = SynthesizeArray(room, TwoMicArray(), Static(centre, c.yaw_rad),
                                          {{x, Static(src)}}, 0.0, 6000, options);
    const Eigen::Matrix3Xd mics =
        (Yaw(c.yaw_rad) * TwoMicArray().mic_positions_m).colwise() + centre;
    const Eigen::MatrixXf h = ComputeRir(room, src, mics,
                                         {.fs_hz = fs,
                                          .num_samples = N,
                                          .mic_type = c.type,
                                          .mic_azimuth_rad = c.azimuth_rad + c.yaw_rad,
                                          .mic_elevation_rad = c.elevation_rad,
                                          .highpass = false});
    const Eigen::MatrixXd ref = Convolve(h, x).leftCols(6000);
    EXPECT_LT((y.samples.cast<double>() - ref).norm() / ref.norm(), 1e-5) << ToString(c.type);
  }
}

// The direct path carries the receiver pattern D = ρ + (1 − ρ)·cos θ of each microphone: with the
// array turned by 180° and looking along its own x axis, it faces away from the source, so a
// cardioid hears nothing (D = 0), a hypercardioid hears the signal inverted at half amplitude.
TEST(ArraySynthesis, DirectPathFollowsTheReceiverPattern) {
  ShoeboxRoom room{.size_m = {12.0, 10.0, 6.0}};
  room.beta.fill(0.0);
  const double fs = 16000.0;
  const Eigen::Vector3d centre(8.0, 5.0, 3.0), src(11.0, 5.0, 3.0);
  const Trajectory array = Static(centre, std::numbers::pi);
  const Eigen::VectorXf x = WhiteNoise(4000, 5);
  const auto render = [&](MicType type, double azimuth_rad) {
    return SynthesizeArray(room, TwoMicArray(), array, {{x, Static(src)}}, 0.0, 4000,
                           {.fs_hz = fs,
                            .early_max_order = 0,
                            .late_reverb = false,
                            .highpass = false,
                            .mic_type = type,
                            .mic_azimuth_rad = azimuth_rad})
        .samples;
  };
  const Eigen::MatrixXf omni = render(MicType::kOmni, 0.0);
  const Eigen::Matrix3Xd mics =
      (Yaw(std::numbers::pi) * TwoMicArray().mic_positions_m).colwise() + centre;
  for (MicType type : {MicType::kSubcardioid, MicType::kCardioid, MicType::kHypercardioid,
                       MicType::kBidirectional}) {
    for (double azimuth_rad : {0.0, 0.5 * std::numbers::pi, 2.5}) {
      const Eigen::MatrixXf y = render(type, azimuth_rad);
      // look direction in the room frame: the array's yaw of π added to the azimuth
      const Eigen::Vector3d look = LookDirection(azimuth_rad + std::numbers::pi, 0.0);
      for (int m = 0; m < 2; ++m) {
        const Eigen::Vector3d R = (src - mics.col(m)).normalized();
        const double rho = DirectivityRho(type);
        const double D = rho + (1.0 - rho) * look.dot(R);
        const double error =
            (y.row(m).cast<double>() - D * omni.row(m).cast<double>()).norm() /
            omni.row(m).cast<double>().norm();
        EXPECT_LT(error, 1e-5) << ToString(type) << ", azimuth " << azimuth_rad << ", D = " << D;
      }
    }
  }
  // facing away: a cardioid is deaf, a hypercardioid inverts at half amplitude
  EXPECT_LT(render(MicType::kCardioid, 0.0).norm(), 1e-3 * omni.norm());
  EXPECT_NEAR(render(MicType::kHypercardioid, 0.0).row(0).dot(omni.row(0)) /
                  omni.row(0).squaredNorm(),
              -0.5, 1e-3);
}

// The time differences through the synthesis: white noise from a far static source, anechoic; the interpolated
// GCC-PHAT lag of every Azure Kinect pair equals (|r_i − s| − |r_j − s|)/c·fs within 0.05 sample.
TEST(ArraySynthesis, TdoaAcrossTheArrayMatchesGeometry) {
  ShoeboxRoom room{.size_m = {20.0, 16.0, 8.0}};
  room.beta.fill(0.0);
  const double fs = 16000.0, yaw_rad = 0.6;
  const Eigen::Vector3d centre(14.0, 8.0, 2.0);
  const Eigen::Vector3d src = centre + 7.0 * LookDirection(2.4, 0.2);
  const ArrayGeometry kinect = AzureKinectArray();
  const AudioSignal y = SynthesizeArray(
      room, kinect, Static(centre, yaw_rad), {{WhiteNoise(4000, 21), Static(src)}}, 0.0, 4500,
      {.fs_hz = fs, .early_max_order = 0, .late_reverb = false, .highpass = false});
  const Eigen::Matrix3Xd mics = (Yaw(yaw_rad) * kinect.mic_positions_m).colwise() + centre;
  for (Eigen::Index i = 0; i < mics.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < mics.cols(); ++j) {
      const double expected =
          ((mics.col(i) - src).norm() - (mics.col(j) - src).norm()) / room.c_mps * fs;
      EXPECT_NEAR(testing::GccPhatTdoa(y.samples.row(i), y.samples.row(j), 8, 0.9), expected,
                  0.05)
          << "pair " << i << "-" << j;
    }
  }
}

// Moving source with reflections against the RIR definition: a plain emission-indexed
// time-varying convolution y_m(n) = Σ_k h_k(m, n − k)·x(k), with h_k the full static RIR
// (ComputeRir) of the source position at emission, recomputed every 16 samples (2 ms). The
// synthesis with the late part re-imaged every block agrees within −30 dB relative L2 for a source
// at 0.2 m/s in a T60 = 0.15 s room (observed −40 dB).
TEST(ArraySynthesis, MovingSourceMatchesTimeVaryingRirReference) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.15, room.c_mps);
  const double fs = 8000.0;
  const int N = 1200, R = 16;
  const Eigen::Index len = 4000, frames = len + N;
  const Eigen::VectorXf x = WhiteNoise(len, 8);
  const Trajectory source = Line({1.0, 0.9, 1.4}, {1.1, 0.9, 1.4}, 0.5);
  const Eigen::Vector3d centre(2.9, 2.2, 1.2);
  const SynthesisOptions options{.fs_hz = fs,
                                 .late_update_s = 256.0 / fs,
                                 .late_samples = N,
                                 .late_sinc_taps = 0,
                                 .direct_sinc_taps = SincTaps(fs),
                                 .highpass = false};
  const AudioSignal y =
      SynthesizeArray(room, TwoMicArray(), Static(centre), {{x, source}}, 0.0, frames, options);

  const Eigen::Matrix3Xd mics = TwoMicArray().mic_positions_m.colwise() + centre;
  const RirGenerator generator(room, {.fs_hz = fs, .num_samples = N, .highpass = false});
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(2, frames);
  for (Eigen::Index k0 = 0; k0 < len; k0 += R) {
    const double t_s = (static_cast<double>(k0) + 0.5 * (R - 1)) / fs;
    const Eigen::MatrixXd part =
        Convolve(generator.Compute(PoseAt(source, t_s).translation(), mics), x.segment(k0, R));
    const Eigen::Index n = std::min<Eigen::Index>(part.cols(), frames - k0);
    ref.middleCols(k0, n) += part.leftCols(n);
  }
  const double error_db =
      20.0 * std::log10((y.samples.cast<double>() - ref).norm() / ref.norm());
  RecordProperty("relative_l2_db", std::to_string(error_db));
  EXPECT_LT(error_db, -30.0);
}

// Energy in 50 ms frames (dB), frames whose energy is within 60 dB of the loudest.
std::vector<double> FrameEnergyDb(const Eigen::MatrixXf& y, Eigen::Index frame) {
  std::vector<double> db;
  for (Eigen::Index n = 0; n + frame <= y.cols(); n += frame) {
    db.push_back(10.0 * std::log10(y.middleCols(n, frame).cast<double>().squaredNorm()));
  }
  return db;
}

// The late part re-imaged every late_update_s = 0.5 s (default) instead of every 32 ms block, for a
// source at 0.1 m/s in a T60 = 0.3 s room, an interrupted noise: the output stays within −20 dB
// relative L2 of the per-block synthesis (observed −22 dB), every 50 ms frame within 1.5 dB of its
// energy and the decay after the noise stops (Schroeder T20) within 5 % (observed +2.5 %). The
// largest frame deviation (observed −0.9 dB) falls in the decay right after the noise stops: the
// linear blend of two keyframe RIRs that are partly decorrelated loses energy, up to 3 dB when
// they are fully decorrelated.
TEST(ArraySynthesis, LateKeyframesStayCloseToPerBlockLate) {
  ShoeboxRoom room{.size_m = {5.0, 4.0, 3.0}};
  room.beta = SabineBetaFromT60(room.size_m, 0.3, room.c_mps);
  const double fs = 8000.0;
  const Eigen::Index noise = 6000, frames = 9600;
  Eigen::VectorXf x = Eigen::VectorXf::Zero(frames);
  x.head(noise) = WhiteNoise(noise, 4);
  const std::vector<SoundSource> sources{{x, Line({1.0, 1.0, 1.4}, {1.12, 1.0, 1.4}, 1.2)}};
  const Trajectory array = Static({3.6, 2.7, 1.2});
  const SynthesisOptions keyframes{.fs_hz = fs, .highpass = false};
  SynthesisOptions per_block = keyframes;
  per_block.late_update_s = 0.5 * keyframes.block_samples / fs;
  const Eigen::MatrixXf fast =
      SynthesizeArray(room, TwoMicArray(), array, sources, 0.0, frames, keyframes).samples;
  const Eigen::MatrixXf exact =
      SynthesizeArray(room, TwoMicArray(), array, sources, 0.0, frames, per_block).samples;

  const double error_db = 20.0 * std::log10((fast - exact).norm() / exact.norm());
  RecordProperty("relative_l2_db", std::to_string(error_db));
  EXPECT_LT(error_db, -20.0);
  const std::vector<double> e_fast = FrameEnergyDb(fast, 400), e_exact = FrameEnergyDb(exact, 400);
  const double loudest = *std::max_element(e_exact.begin(), e_exact.end());
  for (std::size_t f = 0; f < e_exact.size(); ++f) {
    if (e_exact[f] < loudest - 60.0) continue;
    EXPECT_NEAR(e_fast[f], e_exact[f], 1.5) << "frame " << f;
  }
  // Schroeder decay of the tail after the noise stops, fitted from −5 to −25 dB
  const auto t20 = [&](const Eigen::MatrixXf& y) {
    const Eigen::VectorXd energy = y.row(0).tail(frames - noise).cast<double>().array().square();
    return testing::SchroederT60_s(energy, fs);
  };
  RecordProperty("t20_fast_s", std::to_string(t20(fast)));
  RecordProperty("t20_exact_s", std::to_string(t20(exact)));
  EXPECT_NEAR(t20(fast) / t20(exact), 1.0, 0.05);
}

// A 1 kHz tone on a source approaching a microphone at 10 m/s is heard at f·c/(c − v); a microphone
// approaching a static source hears f·(c + v)/c. Tolerance: 1 % of the shift.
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
  const Eigen::Index begin = 4000;
  const Eigen::VectorXf heard = y.samples.row(1).segment(begin, n - begin).transpose();
  double tone = 0.0, far = 0.0;
  for (double f = 100.0; f < 0.5 * fs - 100.0; f += 5.0) {
    const double p = std::pow(HannDtftMagnitude(heard, f, fs), 2);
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

TEST(ArraySynthesis, BadInputNamesWhatAndWhere) {
  const ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  const SynthesisOptions o{.fs_hz = 8000.0};
  const Trajectory array = Static({2.9, 2.2, 1.2});
  const Eigen::VectorXf x = WhiteNoise(800, 1);
  ExpectErrorContaining<InputError>(
      [&] { SynthesizeArray(room, TwoMicArray(), array, {{x, {}}}, 0.0, 800, o); },
      {"source 0 trajectory is empty", "at least one pose is needed"});
  ExpectErrorContaining<InputError>(
      [&] { SynthesizeArray(room, TwoMicArray(), {}, {}, 0.0, 800, o); },
      {"array trajectory is empty", "at least one pose is needed"});
  Trajectory back = Line({1.0, 1.0, 1.0}, {1.5, 1.0, 1.0}, 1.0);
  back[1].t_s = 0.0;
  ExpectErrorContaining<InputError>(
      [&] { SynthesizeArray(room, TwoMicArray(), array, {{x, back}}, 0.0, 800, o); },
      {"source 0 trajectory: t_s = 0 at pose 1", "timestamps must strictly increase"});
  Eigen::VectorXf bad = x;
  bad(17) = std::numeric_limits<float>::quiet_NaN();
  ExpectErrorContaining<InputError>(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array,
                        {{x, Static({1, 1, 1})}, {bad, Static({1, 1, 1})}}, 0.0, 800, o);
      },
      {"source 1 signal: sample 17 is nan"});
  // the source leaves the 4 m room; so does the array (its first microphone at y + 0.02 m)
  ExpectErrorContaining<InputError>(
      [&] {
        SynthesizeArray(room, TwoMicArray(), array, {{x, Line({1, 1, 1}, {5, 1, 1}, 0.1)}}, 0.0,
                        800, o);
      },
      {"source 0 at pose 1 of its trajectory (t = 0.1 s) = (5, 1, 1) m is not strictly inside "
       "the room (4, 3.5, 2.5) m"});
  ExpectErrorContaining<InputError>(
      [&] {
        SynthesizeArray(room, TwoMicArray(), Line({2, 1, 1}, {4.01, 1, 1}, 0.1),
                        {{x, Static({1, 1, 1})}}, 0.0, 800, o);
      },
      {"microphone 0 at pose 1 of its trajectory (t = 0.1 s) = (4.01, 1.02, 1) m is not strictly "
       "inside the room"});
  ExpectErrorContaining<ConfigError>(
      [&] { SynthesizeArray(room, TwoMicArray(), array, {}, 0.0, 800, {.fs_hz = 0.0}); },
      {"SynthesisOptions::fs_hz = 0", "violated: 250 <= fs_hz <= 384000"});
}

}  // namespace
}  // namespace doaslam::sim
