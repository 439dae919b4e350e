// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/scenario_audio.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <numbers>

#include "doaslam/error.hpp"
#include "doaslam/sim/array_synthesis.hpp"
#include "doaslam/sim/diffuse_noise.hpp"
#include "doaslam/sim/robot_noise.hpp"
#include "doaslam/sim/sensor_model.hpp"

namespace doaslam::sim {

namespace {

using dataset::SoundProfile;

constexpr double kPoseStep_s = 0.01;   // pose sampling of moving sources and the array
constexpr double kPoseMargin_s = 0.1;  // poses sampled beyond [0, duration] for delays

std::uint64_t Seed(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t x = seed + 0x9e3779b97f4a7c15ULL * (salt + 1);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Eigen::Index NumSamples(const dataset::Scenario& s) {
  return static_cast<Eigen::Index>(std::floor(s.duration_s * s.audio.sample_rate_hz + 1e-9));
}

// the array's poses as the synthesis samples them, beyond [0, duration_s] for the delays
Trajectory ArrayTrajectory(const dataset::Scenario& s, const ScenarioMotion& motion) {
  return SampleTrajectory([&](double t) { return motion.WorldFromArray(t); }, -kPoseMargin_s,
                          s.duration_s + kPoseMargin_s, kPoseStep_s);
}

}  // namespace

ShoeboxRoom ScenarioRoom(const dataset::Scenario& s) {
  ShoeboxRoom room{.size_m = s.room.size_m};
  if (s.room.absorption) {
    for (int w = 0; w < 6; ++w) {
      room.beta[static_cast<std::size_t>(w)] =
          std::sqrt(1.0 - (*s.room.absorption)[static_cast<std::size_t>(w)]);
    }
  } else {
    try {
      room.beta = SabineBetaFromT60(room.size_m, s.room.t60_s.value_or(0.4), room.c_mps);
    } catch (const InputError& e) {
      // the scenario's file (or built-in name) and key; its line went with the reader
      throw InputError(s.source_name + ": room.t60_s: " + e.what());
    }
  }
  return room;
}

void CheckArrayInsideRoom(const dataset::Scenario& s, const ScenarioMotion& motion) {
  try {
    CheckInsideRoom(ShoeboxRoom{.size_m = s.room.size_m}, AzureKinectArray(),
                    ArrayTrajectory(s, motion), {});
  } catch (const InputError& e) {
    throw InputError(s.rig.array_where + e.what());
  }
}

AudioSignal SimulateScenarioAudio(const dataset::Scenario& s, const ScenarioMotion& motion,
                                  int num_threads) {
  const double fs = s.audio.sample_rate_hz;
  const Eigen::Index n = NumSamples(s);
  const double t0 = -kPoseMargin_s, t1 = s.duration_s + kPoseMargin_s;
  const ArrayGeometry array = AzureKinectArray();
  const Trajectory world_from_array = ArrayTrajectory(s, motion);
  // one source of robot noise per sounding robot, driven by its speed profile
  std::vector<SoundSource> sources;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].sound == SoundProfile::kSilent) continue;
    SoundSource source{.world_from_source =
                           SampleTrajectory([&](double t) { return motion.WorldFromRobot(i, t); },
                                            t0, t1, kPoseStep_s)};
    RobotNoiseOptions options = RobotNoisePreset(s.robots[i].sound);
    options.fs_hz = fs;
    options.seed = Seed(s.seed, 100 + i);
    source.signal = RobotNoise(SpeedProfile(source.world_from_source, 0.0, n, fs), options);
    sources.push_back(std::move(source));
  }
  const ShoeboxRoom room = ScenarioRoom(s);
  AudioSignal pressure{.sample_rate_hz = fs, .samples = Eigen::MatrixXf::Zero(array.NumMics(), n)};
  // one synthesis per source on the workers, summed in source order: the result does not depend
  // on the number of threads
  std::vector<AudioSignal> heard(sources.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < sources.size(); i = next++) {
      try {
        heard[i] = SynthesizeArray(room, array, world_from_array, {sources[i]}, 0.0, n,
                                   {.fs_hz = fs, .num_threads = 1});
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  const auto num_workers = std::min<std::size_t>(sources.size(), std::max(1, num_threads));
  for (std::size_t w = 1; w < num_workers; ++w) workers.emplace_back(worker);
  worker();
  for (auto& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
  for (const auto& h : heard) pressure.samples += h.samples;
  if (s.audio.ambient_db_spl > 0.0) {
    const AudioSignal ambient = DiffuseNoise(array, n,
                                             {.fs_hz = fs,
                                              .c_mps = room.c_mps,
                                              .rms = DbSplToPascal(s.audio.ambient_db_spl),
                                              .seed = Seed(s.seed, 1)});
    pressure.samples += ambient.samples;
  }
  return Digitize(pressure, {.add_self_noise = s.audio.sensor_noise, .seed = Seed(s.seed, 2)})
      .signal;
}

std::vector<dataset::DoaLabel> ScenarioDoaGroundTruth(const dataset::Scenario& s,
                                                      const ScenarioMotion& motion) {
  const double fs = s.audio.sample_rate_hz;
  const Eigen::Index n = NumSamples(s);
  std::vector<dataset::DoaLabel> labels;
  for (Eigen::Index k = 0; k * kDoaHopSamples + kDoaFrameSamples <= n; ++k) {
    const double t = static_cast<double>(k * kDoaHopSamples + kDoaFrameSamples / 2) / fs;
    const Eigen::Isometry3d array_from_world = motion.WorldFromArray(t).inverse();
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const auto& robot = s.robots[i];
      if (robot.sound == SoundProfile::kSilent) continue;
      const bool fan = RobotNoisePreset(robot.sound).fan_rpm > 0.0;
      if (!fan && motion.robots[i].Velocity(t).norm() < kMinActiveSpeed_mps) continue;
      const Eigen::Vector3d p = array_from_world * motion.WorldFromRobot(i, t).translation();
      double azimuth_deg = std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi;
      if (azimuth_deg <= -180.0) azimuth_deg = 180.0;
      labels.push_back(
          {.t_s = t,
           .source_id = static_cast<int>(i + 1),
           .azimuth_deg = azimuth_deg,
           .elevation_deg = std::atan2(p.z(), std::hypot(p.x(), p.y())) * 180.0 / std::numbers::pi,
           .range_m = p.norm()});
    }
  }
  return labels;
}

}  // namespace doaslam::sim
