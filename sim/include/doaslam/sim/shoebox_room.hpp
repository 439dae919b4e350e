// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace doaslam::sim {

/// Wall order used everywhere, as in Habets' rir_generator: x=0, x=Lx, y=0, y=Ly, z=0, z=Lz.
constexpr std::array<const char*, 6> kWallNames = {"x=0", "x=Lx", "y=0", "y=Ly", "z=0", "z=Lz"};

/// A shoebox room with its origin at one corner (ALGORITHMS.md §7.1).
struct ShoeboxRoom {
  Eigen::Vector3d size_m{6.0, 5.0, 3.0};  // (Lx, Ly, Lz), metres, all > 0
  std::array<double, 6> beta{0.9, 0.9, 0.9,
                             0.9, 0.9, 0.9};  // amplitude reflection, [0, 1), kWallNames order
  double c_mps = 343.0;                       // speed of sound, m/s

  double Volume_m3() const { return size_m.prod(); }
  double SurfaceArea_m2() const;
  /// Area of wall w (0..5, kWallNames order), square metres.
  double WallArea_m2(int w) const;

  /// Throws ConfigError naming the field, the value and the rule.
  void Validate() const;
};

/// Whether `p_m` is finite and strictly inside `room` (the image method's domain).
bool IsInsideRoom(const ShoeboxRoom& room, const Eigen::Vector3d& p_m);

/// Throws InputError unless IsInsideRoom; `what` names the point in the message (e.g. "source",
/// "microphone 3").
void CheckInsideRoom(const ShoeboxRoom& room, const Eigen::Vector3d& p_m, const std::string& what);

/// Throws InputError when the source and a receiver (`what`, e.g. "microphone 3") are less than
/// 1 nm apart: the direct path's amplitude 1/(4πr) is infinite at r = 0.
void CheckSourceApart(const Eigen::Vector3d& source_m, const Eigen::Vector3d& receiver_m,
                      const std::string& what);

/// Uniform β on all walls from a T60 by inverting Sabine's formula (ALGORITHMS.md §7.1):
/// α = 24·ln10·V / (c·S·T60), β = √(1 − α). Throws InputError for a non-positive or non-finite T60
/// or when α > 1 (the room cannot be that dry).
std::array<double, 6> SabineBetaFromT60(const Eigen::Vector3d& size_m, double t60_s, double c_mps);

/// Sabine reverberation time 24·ln10·V / (c·Σ_w S_w·(1 − β_w²)), seconds (infinite for β = 1).
double SabineT60_s(const ShoeboxRoom& room);

/// Eyring reverberation time −24·ln10·V / (c·S·ln(1 − ᾱ)), ᾱ the area-weighted mean of 1 − β².
double EyringT60_s(const ShoeboxRoom& room);

/// Habets' default RIR length: Sabine T60 clamped to ≥ 0.128 s, times fs, in samples.
int DefaultRirSamples(const ShoeboxRoom& room, double fs_hz);

}  // namespace doaslam::sim
