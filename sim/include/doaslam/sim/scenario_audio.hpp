// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Audio of a scenario: every sounding robot is a moving source of speed-dependent robot noise
// (ALGORITHMS.md §7.4) heard by the array riding the rig, plus diffuse ambience and sensor noise
// (ALGORITHMS.md §7.5, §7.6); and the matching DOA ground truth.
#pragma once

#include <vector>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/scenario.hpp"
#include "doaslam/sim/scenario_motion.hpp"
#include "doaslam/sim/shoebox_room.hpp"

namespace doaslam::sim {

/// Audio frames of the DOA ground truth: 256 samples every 128 (ALGORITHMS.md §1, §7.7).
constexpr int kDoaFrameSamples = 256;
constexpr int kDoaHopSamples = 128;
/// A sounding robot is active while it moves at least this fast (or runs a fan).
constexpr double kMinActiveSpeed_mps = 0.02;

/// Room acoustics of the scenario: size and uniform Sabine β from t60_s, or β = √(1 − α).
ShoeboxRoom ScenarioRoom(const dataset::Scenario& scenario);

/// Throws InputError "<file>:<line>: rig.T_cam_array: microphone k at pose … of its trajectory
/// (t = … s) = (x, y, z) m is not strictly inside the room …" when a microphone of the array
/// leaves the room at a pose the synthesis samples (every 0.01 s; sim::CheckInsideRoom).
void CheckArrayInsideRoom(const dataset::Scenario& scenario, const ScenarioMotion& motion);

/// The Azure Kinect recording (full scale 1.0) over [0, duration_s), sample 0 at t = 0.
/// Deterministic in the scenario seed; `num_threads` workers share the synthesis.
AudioSignal SimulateScenarioAudio(const dataset::Scenario& scenario, const ScenarioMotion& motion,
                                  int num_threads);

/// One label per active source per audio frame, stamped at the frame centre (k·128 + 128)/fs,
/// from the instantaneous geometry in the array frame.
std::vector<dataset::DoaLabel> ScenarioDoaGroundTruth(const dataset::Scenario& scenario,
                                                      const ScenarioMotion& motion);

}  // namespace doaslam::sim
