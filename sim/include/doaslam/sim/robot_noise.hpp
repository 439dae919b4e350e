// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Speed-dependent robot noise (ALGORITHMS.md §7.4, the project's own model): motor whine and
// gear-mesh harmonics with sidebands, by phase accumulation with AR(1) frequency jitter, plus
// rolling noise (pink, amplitude-modulated at the wheel or tread-lug rate) and an optional constant
// fan.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::sim {

struct RobotNoiseOptions {
  double fs_hz = 16000.0;           // sample rate, Hz
  double wheel_radius_m = 0.035;    // wheel radius: f_w = v / (2π·r)
  double gear_ratio = 30.0;         // motor revolutions per wheel revolution: f_m = G·f_w
  int pole_pairs = 4;               // electrical whine fundamental = pole_pairs·f_m
  int gear_teeth = 12;              // gear-mesh fundamental = gear_teeth·f_m, sidebands ± f_m
  int num_harmonics = 3;            // harmonics per tonal line (amplitude 1/h)
  double tonal_db_spl_1m = 50.0;    // RMS level of each tonal fundamental at v_ref, dB SPL at 1 m
  double rolling_db_spl_1m = 45.0;  // rolling-noise RMS level at v_ref, dB SPL at 1 m
  double v_ref_mps = 0.5;       // speed of the reference levels; levels scale as 20·log10(v/v_ref)
  int tread_lugs = 0;           // rolling noise modulated at tread_lugs·f_w; 0 = at f_w
  double am_depth = 0.3;        // modulation depth of the rolling noise, [0, 1]
  double fan_rpm = 0.0;         // fan speed; 0 = no fan
  int fan_blades = 7;           // fan blade-pass = blades·rpm/60, 3 harmonics
  double fan_db_spl_1m = 40.0;  // fan blade-pass RMS level, dB SPL at 1 m
  double jitter_std = 0.003;    // stationary std of the relative frequency jitter ε
  double jitter_corr = 0.9995;  // AR(1) coefficient of ε per sample, [0, 1)
  std::uint64_t seed = 1;       // jitter and rolling-noise seed
  /// Throws ConfigError naming the field.
  void Validate() const;
};

/// Parameters of a sounding robot's noise (levels are assumptions to tune, ALGORITHMS.md §7.4);
/// throws InputError for kSilent, which has none.
RobotNoiseOptions RobotNoisePreset(dataset::SoundProfile profile);

/// Source signal (SoundSource units: 4π·pressure at 1 m, Pa·m) for a speed profile in m/s, one
/// value per output sample. Lines at or above Nyquist are left out. Same seed, same output.
/// Throws InputError for a negative or non-finite speed.
Eigen::VectorXf RobotNoise(const Eigen::VectorXd& speed_mps, const RobotNoiseOptions& options);

/// Per-sample speed |ds/dt| of a trajectory (central differences of PoseAt) at t_start_s + n/fs.
Eigen::VectorXd SpeedProfile(const Trajectory& world_from_body, double t_start_s,
                             Eigen::Index num_samples, double fs_hz);

}  // namespace doaslam::sim
