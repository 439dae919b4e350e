// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Array signals for moving sources and a moving array in a shoebox room (ALGORITHMS.md §7.3):
// per-sample fractional-delay direct path at the retarded time, early reflections re-imaged every
// Hann-windowed overlap-add block of the input, the late part re-imaged less often and blended by
// linear weights on the input.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/geometry/stamped_pose.hpp"
#include "doaslam/sim/mic_directivity.hpp"
#include "doaslam/sim/shoebox_room.hpp"

namespace doaslam::sim {

/// An omnidirectional point source. In the 1/(4πr) convention of rir_generator, the pressure at
/// distance r in free field is signal/(4π·r); a source of p_1m Pa at 1 m has signal = 4π·p_1m.
struct SoundSource {
  Eigen::VectorXf signal;        // emitted samples at SynthesisOptions::fs_hz
  Trajectory world_from_source;  // pose over time; world frame = room frame (origin at a corner)
};

struct SynthesisOptions {
  double fs_hz = 16000.0;        // sample rate of the source signals and the output, Hz
  int block_samples = 512;       // Hann overlap-add block B on the input (hop B/2), even, >= 16
  int early_max_order = 3;       // reflections of order 1..K are re-imaged every block
  double late_update_s = 0.5;    // interval between re-imaging the late part (order > K), s
  int late_samples = 0;          // late RIR length; 0 = DefaultRirSamples (Sabine T60 · fs)
  int late_sinc_taps = 32;       // windowed-sinc length for late images; 0 = Habets' 8 ms
  int direct_sinc_taps = 64;     // fractional-delay interpolator of the direct path, even
  int direct_knot_samples = 16;  // exact retarded-time solutions every this many output samples
  bool late_reverb = true;       // include reflections of order > K
  bool highpass = true;          // Allen–Berkley 100 Hz high-pass on every output channel
  int num_threads = 1;           // std::thread workers over ~1 s chunks of every source, >= 1
  MicType mic_type = MicType::kOmni;  // receiver pattern of every microphone (ALGORITHMS.md §7.2)
  double mic_azimuth_rad = 0.0;    // look direction in the array frame (x forward, y left, z up),
  double mic_elevation_rad = 0.0;  // azimuth and elevation; it turns with the array

  /// Throws ConfigError naming the field.
  void Validate() const;
};

/// Renders `num_frames` samples of every microphone of `array` carried by `world_from_array`.
/// Output sample n and source sample k are stamped t_start_s + n/fs and t_start_s + k/fs on the
/// same clock; a source sample is heard after the propagation delay (emission-indexed). The direct
/// path solves the retarded time for both motions; reflections use the source and microphone
/// positions at each block's centre emission time (array motion during propagation is ignored,
/// a few cm at 1 m/s, ALGORITHMS.md §7.3). Every path is weighted by the receiver pattern
/// ρ + (1 − ρ)·cos θ, θ between the look direction and the arriving path (ALGORITHMS.md §7.2).
/// Output is the sum over sources, in the signal units of SoundSource. Throws InputError for an
/// empty or non-monotonic trajectory, a non-finite signal sample, or a source or microphone that
/// leaves the room; ConfigError for invalid options, room or array.
/// Throws InputError "microphone m at pose k of its trajectory (t = … s) = (x, y, z) m is not
/// strictly inside the room …" (or "source s at pose k …") for the first pose that leaves the
/// room: the image-source model holds inside it only. SynthesizeArray checks this first.
void CheckInsideRoom(const ShoeboxRoom& room, const ArrayGeometry& array,
                     const Trajectory& world_from_array, const std::vector<SoundSource>& sources);

AudioSignal SynthesizeArray(const ShoeboxRoom& room, const ArrayGeometry& array,
                            const Trajectory& world_from_array,
                            const std::vector<SoundSource>& sources, double t_start_s,
                            Eigen::Index num_frames, const SynthesisOptions& options = {});

}  // namespace doaslam::sim
