// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Shoebox room impulse responses by the image-source method with the parameter definitions of
// Habets' rir_generator (Allen & Berkley 1979; ALGORITHMS.md §7.2).
#pragma once

#include <memory>

#include <Eigen/Core>

#include "doaslam/sim/mic_directivity.hpp"
#include "doaslam/sim/shoebox_room.hpp"

namespace doaslam::sim {

namespace detail {
class WindowedSincTable;
}  // namespace detail

struct RirOptions {
  double fs_hz = 16000.0;             // sample rate, Hz, >= 250
  int num_samples = 0;                // RIR length; 0 = DefaultRirSamples (Sabine T60 · fs)
  int max_order = -1;                 // highest reflection order kept; -1 = every image that fits
  int min_order = 0;                  // lowest reflection order kept; 0 includes the direct path
  MicType mic_type = MicType::kOmni;  // receiver pattern, the same for every microphone
  double mic_azimuth_rad = 0.0;       // receiver look direction in the room frame: azimuth
  double mic_elevation_rad = 0.0;     // receiver look direction in the room frame: elevation
  bool highpass = true;               // Allen–Berkley 100 Hz high-pass over the whole RIR
  int sinc_taps = 0;                  // windowed-sinc length, even; 0 = Habets' 2·round(0.004·fs)
  int sinc_points_per_sample = 128;   // windowed-sinc table resolution (linear interpolation)
  int num_threads = 1;                // std::thread workers over the image loop, >= 1

  /// Throws ConfigError naming the field.
  void Validate() const;
};

/// Taps of the Hann-windowed sinc: T_w = 2·round(0.004·fs) (8 ms), ALGORITHMS.md §7.2.
int SincTaps(double fs_hz);

/// Allen–Berkley high-pass, H(z) = (1 − z⁻¹)(1 − R₁z⁻¹) / (1 − 2R₁cos W·z⁻¹ + R₁²z⁻²) with
/// W = 2π·100/fs, R₁ = e^{−W}, applied in place with zero initial state (ALGORITHMS.md §7.2).
void AllenBerkleyHighpass(double fs_hz, float* x, int n);

/// Image-source RIR generator for one room and one option set. Holds the windowed-sinc table so
/// that repeated calls (moving sources) do not rebuild it. Compute() is const and keeps no state,
/// so one generator may serve several threads.
class RirGenerator {
 public:
  /// Validates both arguments (ConfigError).
  RirGenerator(const ShoeboxRoom& room, const RirOptions& options);

  const ShoeboxRoom& Room() const { return room_; }
  const RirOptions& Options() const { return options_; }
  /// Resolved RIR length in samples.
  int NumSamples() const { return num_samples_; }

  /// RIRs from `source_m` to each column of `mics_m` (room frame, metres), one row per microphone,
  /// not normalised (1/(4πr) amplitude convention). Throws InputError if the source or a microphone
  /// is not strictly inside the room.
  Eigen::MatrixXf Compute(const Eigen::Vector3d& source_m, const Eigen::Matrix3Xd& mics_m) const;
  /// As above with the receivers' look direction `look_dir` (unit vector, room frame) in place of
  /// the options' azimuth and elevation, for an array that rotates.
  Eigen::MatrixXf Compute(const Eigen::Vector3d& source_m, const Eigen::Matrix3Xd& mics_m,
                          const Eigen::Vector3d& look_dir) const;

 private:
  ShoeboxRoom room_;
  RirOptions options_;
  int num_samples_ = 0;
  std::shared_ptr<const detail::WindowedSincTable> sinc_;  // ALGORITHMS.md §7.2 (fast loop)
};

/// One-shot RirGenerator(room, options).Compute(source_m, mics_m).
Eigen::MatrixXf ComputeRir(const ShoeboxRoom& room, const Eigen::Vector3d& source_m,
                           const Eigen::Matrix3Xd& mics_m, const RirOptions& options = {});

}  // namespace doaslam::sim
