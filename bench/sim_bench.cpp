// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Room acoustics: image-source RIRs (fast vs the plain reference loop, ALGORITHMS.md §7.2) and
// moving-source array synthesis (ALGORITHMS.md §7.3); their cost against T60 and the number of
// sources (BM_Scaling*).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/sim/array_synthesis.hpp"
#include "doaslam/sim/rir.hpp"
#include "sim/reference_rir.hpp"

namespace doaslam::sim {
namespace {

// 6×5×3 m room, Azure Kinect array at (3.2, 2.1, 1.0) m, source at (1.5, 3.5, 1.6) m, 16 kHz.
struct RirFixture {
  ShoeboxRoom room;
  Eigen::Vector3d source_m{1.5, 3.5, 1.6};
  Eigen::Matrix3Xd mics_m;
  RirOptions options;

  RirFixture(double t60_s, int threads) {
    room.beta = SabineBetaFromT60(room.size_m, t60_s, room.c_mps);
    mics_m = AzureKinectArray().mic_positions_m.colwise() + Eigen::Vector3d(3.2, 2.1, 1.0);
    options = {
        .fs_hz = 16000.0, .num_samples = static_cast<int>(t60_s * 16000.0), .num_threads = threads};
  }
};

void BM_RirFast(benchmark::State& state) {
  const RirFixture f(static_cast<double>(state.range(0)) / 1000.0,
                     static_cast<int>(state.range(1)));
  const RirGenerator generator(f.room, f.options);
  for (auto _ : state) benchmark::DoNotOptimize(generator.Compute(f.source_m, f.mics_m));
  state.SetLabel("T60 " + std::to_string(state.range(0)) + " ms, " +
                 std::to_string(state.range(1)) + " thread(s)");
}
BENCHMARK(BM_RirFast)
    ->ArgsProduct({{300, 600}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// scaling: T60 0.2 ... 0.8 s on one thread (image count and RIR length grow with T60)
BENCHMARK(BM_RirFast)
    ->Name("BM_ScalingRirT60")
    ->ArgsProduct({{200, 300, 400, 500, 600, 700, 800}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RirReference(benchmark::State& state) {
  const RirFixture f(static_cast<double>(state.range(0)) / 1000.0, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(testing::ReferenceRir(f.room, f.source_m, f.mics_m, f.options));
  }
  state.SetLabel("T60 " + std::to_string(state.range(0)) + " ms, 1 thread");
}
BENCHMARK(BM_RirReference)->Arg(300)->Arg(600)->Unit(benchmark::kMillisecond)->Iterations(1);

// `num_sources` sources moving at 0.5–1 m/s on straight lines, the Azure Kinect array moving at
// 0.3 m/s, 6×5×3 m, T60 0.4 s, 16 kHz, `duration_s` of audio. Items = audio seconds.
void SynthesizeMovingSources(benchmark::State& state, double duration_s, int threads,
                             int num_sources) {
  const double fs = 16000.0;
  const auto frames = static_cast<Eigen::Index>(duration_s * fs);
  ShoeboxRoom room;
  room.beta = SabineBetaFromT60(room.size_m, 0.4, room.c_mps);
  std::mt19937 rng(11);
  std::normal_distribution<float> noise;
  std::uniform_real_distribution<double> angle(0.0, 2.0 * 3.14159265358979);
  const auto line = [&](const Eigen::Vector3d& from, double speed_mps) {
    const double a = angle(rng);
    const Eigen::Vector3d to =
        from + speed_mps * duration_s * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    Trajectory t(2);
    t[0].world_from_body.translation() = from;
    t[1].t_s = duration_s;
    t[1].world_from_body.translation() =
        to.cwiseMax(Eigen::Vector3d::Constant(0.3))
            .cwiseMin(room.size_m - Eigen::Vector3d::Constant(0.3));
    return t;
  };
  std::vector<SoundSource> sources;
  for (int s = 0; s < num_sources; ++s) {
    Eigen::VectorXf x(frames);
    for (auto& v : x) v = noise(rng);
    sources.push_back(
        {x, line(Eigen::Vector3d(1.0 + 0.9 * s, 1.0 + 0.6 * s, 1.0 + 0.1 * s), 0.5 + 0.1 * s)});
  }
  const Trajectory array = line({3.0, 2.5, 1.2}, 0.3);
  const SynthesisOptions options{.fs_hz = fs, .num_threads = threads};
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        SynthesizeArray(room, AzureKinectArray(), array, sources, 0.0, frames, options));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(duration_s));
}

// 5 sources; range(0) seconds of audio, range(1) threads
void BM_SynthesizeMovingSources(benchmark::State& state) {
  SynthesizeMovingSources(state, static_cast<double>(state.range(0)),
                          static_cast<int>(state.range(1)), 5);
  state.SetLabel(std::to_string(state.range(0)) + " s audio, " + std::to_string(state.range(1)) +
                 " thread(s); items/s = seconds of audio per second (x real time)");
}
BENCHMARK(BM_SynthesizeMovingSources)
    ->Args({10, 1})
    ->Args({10, 2})
    ->Args({60, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// scaling: range(0) sources, 5 s of audio, one thread
void BM_ScalingSynthesisSources(benchmark::State& state) {
  SynthesizeMovingSources(state, 5.0, 1, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_ScalingSynthesisSources)
    ->Arg(1)
    ->Arg(2)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace doaslam::sim
