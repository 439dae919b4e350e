// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// DOA front end and localisers on 7 mics x 16 kHz frames (Azure Kinect layout, 63 or 127 bins),
// and the localisers' cost against the number of bins and microphones (BM_Scaling*).
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "doaslam/audio/stft.hpp"
#include "doaslam/doa/cgmm.hpp"
#include "doaslam/doa/dprtf_estimator.hpp"
#include "doaslam/doa/make_localizer.hpp"

namespace doaslam {
namespace {

constexpr double kFs = 16000.0;

// Two far-field white-noise talkers taking 0.5 s turns at 60 and -100 deg plus sensor noise
// at 20 dB; delays rounded to whole samples (enough for timing).
Eigen::MatrixXf TwoTalkers(double duration_s, const ArrayGeometry& array = AzureKinectArray()) {
  const auto n = static_cast<Eigen::Index>(duration_s * kFs);
  std::mt19937 rng(1);
  std::normal_distribution<float> gauss;
  Eigen::MatrixXf x(array.NumMics(), n);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = 0.1f * gauss(rng);
  const double az[2] = {60.0 * std::numbers::pi / 180.0, -100.0 * std::numbers::pi / 180.0};
  Eigen::VectorXf s(n);
  for (Eigen::Index i = 0; i < n; ++i) s[i] = gauss(rng);
  for (Eigen::Index i = 8000; i < n; ++i) {
    const int who = static_cast<int>((i / 8000) % 2);
    if ((i % 8000) > 6400) continue;  // 0.1 s pause at the end of each turn
    const Eigen::Vector3d u(std::cos(az[who]), std::sin(az[who]), 0.0);
    for (int m = 0; m < array.NumMics(); ++m) {
      const auto lead =
          static_cast<Eigen::Index>(std::lround(array.mic_positions_m.col(m).dot(u) / 343.0 * kFs));
      const Eigen::Index k = std::clamp<Eigen::Index>(i + lead, 0, n - 1);
      x(m, i) += s[k];
    }
  }
  return x;
}

// `mics` of the Azure Kinect array: the centre with 1 (2 mics), 3 at 120 deg (4) or all 6 (7)
// of the circle
ArrayGeometry AzureKinectSubset(int mics) {
  const ArrayGeometry all = AzureKinectArray();
  const std::vector<int> channels = mics == 2 ? std::vector<int>{0, 1}
                                    : mics == 4 ? std::vector<int>{0, 1, 3, 5}
                                                : std::vector<int>{0, 1, 2, 3, 4, 5, 6};
  const auto count = static_cast<Eigen::Index>(channels.size());
  ArrayGeometry subset{.name = all.name + "-" + std::to_string(mics),
                       .mic_positions_m = Eigen::Matrix3Xd(3, count)};
  for (std::size_t i = 0; i < channels.size(); ++i) {
    subset.mic_positions_m.col(static_cast<Eigen::Index>(i)) = all.mic_positions_m.col(channels[i]);
  }
  return subset;
}

StftOptions Band(int last_bin) {
  StftOptions stft;
  stft.last_bin = last_bin;
  return stft;
}

// One STFT frame: 128 new samples of 7 channels, 7 Hamming-windowed 256-point FFTs.
void BM_StftFrame(benchmark::State& state) {
  const Eigen::MatrixXf x = TwoTalkers(1.0);
  Stft stft(7, Band(63));
  Eigen::Index pos = 0;
  for (auto _ : state) {
    stft.Push(x.middleCols(pos, 128),
              [](const Eigen::MatrixXcf& X, double) { benchmark::DoNotOptimize(X.data()); });
    pos = (pos + 128) % (x.cols() - 128);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StftFrame);

// DP-RTF update per frame with (nearly) every bin classified as speech: thresholds 1 make every
// bin above its running minimum a speech bin (worst case).
void BM_DprtfUpdateAllBins(benchmark::State& state) {
  const int bins = static_cast<int>(state.range(0));
  const Eigen::MatrixXf x = TwoTalkers(2.0);
  std::vector<Eigen::MatrixXcf> frames;
  Stft stft(7, Band(bins));
  stft.Push(x, [&](const Eigen::MatrixXcf& X, double) { frames.push_back(X); });
  DprtfOptions options;
  options.speech_threshold = 1.0;
  options.noise_threshold = 1.0;
  DprtfEstimator estimator(7, bins, options);
  DprtfFeatures features;
  features.value.reserve(static_cast<std::size_t>(bins * 21));
  features.slot.reserve(static_cast<std::size_t>(bins * 21));
  std::size_t t = 0;
  long long updated = 0;
  for (auto _ : state) {
    estimator.Update(frames[t], features);
    updated += estimator.NumSpeechBins();
    benchmark::DoNotOptimize(features.value.data());
    t = (t + 1) % frames.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["us_per_bin"] =
      benchmark::Counter(static_cast<double>(updated) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DprtfUpdateAllBins)->Arg(63)->Arg(127)->Unit(benchmark::kMicrosecond);

// CGMM update with all 63 x 21 features valid, 72 candidates: EG (the default) and the bin-level
// recursive EM of the robot-noise settings.
void BM_CgmmUpdate(benchmark::State& state, CgmmUpdate update) {
  std::mt19937 rng(2);
  std::normal_distribution<float> gauss;
  const int slots = 63 * 21;
  Eigen::MatrixXf re = Eigen::MatrixXf::Random(72, slots) * 0.5f;
  Eigen::MatrixXf im = Eigen::MatrixXf::Random(72, slots) * 0.5f;
  Cgmm cgmm(re, im, {.update = update}, 21);
  DprtfFeatures features;
  for (int s = 0; s < slots; ++s) {
    features.value.emplace_back(0.3f * gauss(rng), 0.3f * gauss(rng));
    features.slot.push_back(s);
  }
  for (auto _ : state) {
    cgmm.Update(features);
    benchmark::DoNotOptimize(cgmm.Weights().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_CgmmUpdate, eg, CgmmUpdate::kExponentiatedGradient)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CgmmUpdate, bin_em, CgmmUpdate::kBinRecursiveEm)->Unit(benchmark::kMicrosecond);

// Whole localiser on a two-talker stream pushed in 10 ms chunks; rtf = processing time / audio
// time, items = DOA frames.
void StreamThroughLocalizer(benchmark::State& state, DoaMethod method, const ArrayGeometry& array,
                            int last_bin, double duration_s) {
  const Eigen::MatrixXf x = TwoTalkers(duration_s, array);
  DoaOptions options;
  options.method = method;
  options.stft.last_bin = last_bin;
  long long frames = 0;
  for (auto _ : state) {
    state.PauseTiming();  // the candidate grid and templates are set up once per stream
    auto localizer = MakeDoaLocalizer(array, options);
    state.ResumeTiming();
    for (Eigen::Index j = 0; j + 160 <= x.cols(); j += 160) {
      localizer->Push(x.middleCols(j, 160), [&](const DoaFrame& f) {
        benchmark::DoNotOptimize(f.weights.data());
        ++frames;
      });
    }
  }
  state.SetItemsProcessed(frames);
  state.counters["rtf"] = benchmark::Counter(
      duration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// 10 s stream, 7 mics
void BM_LocalizerStream(benchmark::State& state, DoaMethod method, int last_bin) {
  StreamThroughLocalizer(state, method, AzureKinectArray(), last_bin, 10.0);
}
BENCHMARK_CAPTURE(BM_LocalizerStream, dprtf_63, DoaMethod::kDprtf, 63)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalizerStream, dprtf_127, DoaMethod::kDprtf, 127)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalizerStream, srp_phat_63, DoaMethod::kSrpPhat, 63)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalizerStream, gcc_phat_63, DoaMethod::kGccPhat, 63)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalizerStream, music_63, DoaMethod::kMusic, 63)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalizerStream, normmusic_63, DoaMethod::kNormMusic, 63)
    ->Unit(benchmark::kMillisecond);

// scaling: 2 s stream, 7 mics, bins 1..range(0)
void BM_ScalingDoaBins(benchmark::State& state, DoaMethod method) {
  StreamThroughLocalizer(state, method, AzureKinectArray(), static_cast<int>(state.range(0)), 2.0);
}
BENCHMARK_CAPTURE(BM_ScalingDoaBins, dprtf, DoaMethod::kDprtf)
    ->Arg(15)->Arg(31)->Arg(63)->Arg(127)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScalingDoaBins, srp_phat, DoaMethod::kSrpPhat)
    ->Arg(15)->Arg(31)->Arg(63)->Arg(127)->Unit(benchmark::kMillisecond);

// scaling: 2 s stream, 63 bins, range(0) microphones of the Azure Kinect array
void BM_ScalingDoaMics(benchmark::State& state, DoaMethod method) {
  const ArrayGeometry array = AzureKinectSubset(static_cast<int>(state.range(0)));
  StreamThroughLocalizer(state, method, array, 63, 2.0);
}
BENCHMARK_CAPTURE(BM_ScalingDoaMics, dprtf, DoaMethod::kDprtf)
    ->Arg(2)->Arg(4)->Arg(7)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScalingDoaMics, srp_phat, DoaMethod::kSrpPhat)
    ->Arg(2)->Arg(4)->Arg(7)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace doaslam
