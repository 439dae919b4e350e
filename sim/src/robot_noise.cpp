// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/robot_noise.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/noise.hpp"
#include "doaslam/sim/sensor_model.hpp"
#include "doaslam/sim/trajectory_sampling.hpp"

namespace doaslam::sim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// SoundSource convention: signal = 4π·p at 1 m
constexpr double kSourceScale = 4.0 * std::numbers::pi;

// A tonal line: frequency = ratio · f_m · (1 + ε), RMS amplitude at v_ref.
struct Line {
  double ratio;
  double rms_pa;
};

}  // namespace

void RobotNoiseOptions::Validate() const {
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", fs_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", wheel_radius_m,
                       std::isfinite(wheel_radius_m) && wheel_radius_m > 0.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", gear_ratio,
                       std::isfinite(gear_ratio) && gear_ratio > 0.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", pole_pairs, pole_pairs >= 1);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", gear_teeth, gear_teeth >= 1);
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", num_harmonics, 1, 1000);
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", v_ref_mps, 0.01, 100.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", tread_lugs, tread_lugs >= 0);
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", am_depth, 0.0, 1.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", fan_rpm, std::isfinite(fan_rpm) && fan_rpm >= 0.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", fan_blades, fan_blades >= 1);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", jitter_std, jitter_std >= 0.0 && jitter_std < 0.1);
  // levels up to a jet engine's at 1 m: louder ones leave the level model's float range
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", tonal_db_spl_1m, -100.0, 160.0);
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", rolling_db_spl_1m, -100.0, 160.0);
  DOASLAM_CHECK_RANGE("RobotNoiseOptions", fan_db_spl_1m, -100.0, 160.0);
  DOASLAM_CHECK_OPTION("RobotNoiseOptions", jitter_corr, jitter_corr >= 0.0 && jitter_corr < 1.0);
}

RobotNoiseOptions RobotNoisePreset(dataset::SoundProfile profile) {
  if (profile == dataset::SoundProfile::kSilent) {
    throw InputError("RobotNoisePreset: a silent robot makes no noise");
  }
  if (profile == dataset::SoundProfile::kSmallWheeled) return {};
  return {.wheel_radius_m = 0.08,
          .gear_ratio = 20.0,
          .pole_pairs = 7,
          .gear_teeth = 16,
          .tonal_db_spl_1m = 55.0,
          .rolling_db_spl_1m = 55.0,
          .v_ref_mps = 1.0,
          .tread_lugs = 12,
          .fan_rpm = 3000.0,
          .fan_db_spl_1m = 42.0};
}

Eigen::VectorXf RobotNoise(const Eigen::VectorXd& speed_mps, const RobotNoiseOptions& o) {
  o.Validate();
  for (Eigen::Index n = 0; n < speed_mps.size(); ++n) {
    if (!(std::isfinite(speed_mps(n)) && speed_mps(n) >= 0.0)) {
      throw InputError("speed_mps[" + std::to_string(n) +
                       "] = " + ::doaslam::detail::ValueToString(speed_mps(n)) +
                       "; violated: finite and >= 0");
    }
  }
  const Eigen::Index N = speed_mps.size();
  const double nyquist = 0.5 * o.fs_hz;
  const double tonal = DbSplToPascal(o.tonal_db_spl_1m), fan = DbSplToPascal(o.fan_db_spl_1m);
  // whine and gear-mesh harmonics with gear-mesh sidebands ± f_m, amplitudes 1/h
  std::vector<Line> lines;
  // (ratios in double: h times a count near INT_MAX would overflow int)
  for (int h = 1; h <= o.num_harmonics; ++h) {
    const double whine = h * static_cast<double>(o.pole_pairs);
    const double mesh = h * static_cast<double>(o.gear_teeth);
    lines.push_back({whine, tonal / h});
    lines.push_back({mesh, tonal / h});
    lines.push_back({mesh - 1.0, 0.5 * tonal / h});
    lines.push_back({mesh + 1.0, 0.5 * tonal / h});
  }
  std::vector<double> phase(lines.size(), 0.0), fan_phase(3, 0.0);
  double wheel_phase = 0.0, eps = 0.0;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(
      0.0, o.jitter_std * std::sqrt(1.0 - o.jitter_corr * o.jitter_corr));
  const Eigen::VectorXf rolling =
      PinkNoise(N, o.seed ^ 0x9e3779b97f4a7c15ULL, DbSplToPascal(o.rolling_db_spl_1m));
  const double lug_rate = o.tread_lugs > 0 ? o.tread_lugs : 1.0;
  Eigen::VectorXf out(N);
  for (Eigen::Index n = 0; n < N; ++n) {
    const double v = speed_mps(n), scale = v / o.v_ref_mps;
    // f_w = v/(2πr), f_m = G·f_w; jitter ε is AR(1)
    eps = o.jitter_corr * eps + normal(rng);
    const double f_m = o.gear_ratio * v / (kTwoPi * o.wheel_radius_m) * (1.0 + eps);
    double y = 0.0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double f = lines[i].ratio * f_m;
      phase[i] = std::fmod(phase[i] + kTwoPi * f / o.fs_hz, kTwoPi);
      if (f < nyquist) y += scale * std::sqrt(2.0) * lines[i].rms_pa * std::cos(phase[i]);
    }
    if (o.fan_rpm > 0.0) {
      for (int h = 1; h <= 3; ++h) {
        const double f = h * static_cast<double>(o.fan_blades) * o.fan_rpm / 60.0;
        auto& p = fan_phase[static_cast<std::size_t>(h - 1)];
        p = std::fmod(p + kTwoPi * f / o.fs_hz, kTwoPi);
        if (f < nyquist) y += std::sqrt(2.0) * fan / h * std::cos(p);
      }
    }
    // rolling noise, amplitude-modulated at the wheel or lug rate
    wheel_phase = std::fmod(
        wheel_phase + kTwoPi * lug_rate * v / (kTwoPi * o.wheel_radius_m) / o.fs_hz, kTwoPi);
    y += scale * (1.0 + o.am_depth * std::cos(wheel_phase)) * rolling(n);
    out(n) = static_cast<float>(kSourceScale * y);
  }
  return out;
}

Eigen::VectorXd SpeedProfile(const Trajectory& world_from_body, double t_start_s,
                             Eigen::Index num_samples, double fs_hz) {
  ValidateTrajectory(world_from_body, "speed trajectory");
  if (!(std::isfinite(fs_hz) && fs_hz > 0.0)) {
    throw InputError("fs_hz = " + ::doaslam::detail::ValueToString(fs_hz) +
                     "; violated: fs_hz > 0");
  }
  const double dt = 1.0 / fs_hz;
  Eigen::VectorXd v(num_samples);
  for (Eigen::Index n = 0; n < num_samples; ++n) {
    const double t = t_start_s + static_cast<double>(n) * dt;
    v(n) = (PoseAt(world_from_body, t + dt).translation() -
            PoseAt(world_from_body, t - dt).translation())
               .norm() /
           (2.0 * dt);
  }
  return v;
}

}  // namespace doaslam::sim
