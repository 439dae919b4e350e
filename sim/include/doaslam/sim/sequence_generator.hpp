// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Scenario to complete doaslam sequence (docs/FORMAT.md): rendered RGB, depth and masks, camera
// and object ground truth, audio and DOA ground truth, calibration, metadata, scenario copy.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/sim/scenario_motion.hpp"

namespace doaslam::sim {

struct GenerateOptions {
  bool audio = true;           // write audio.wav, audio.txt and doa_groundtruth.txt
  int num_threads = 1;         // >= 1; with 2 or more, audio is synthesised beside the renderer
  bool overwrite = false;      // replace an existing sequence folder
  std::string scenario_label;  // generator.scenario of sequence.yaml; empty = source_name
  std::string scenario_note;   // comment line prepended to the scenario.yaml copy; may be empty
  std::function<void(int frames_done, int num_frames)> progress;  // called after every frame
  std::function<void(const std::string&)> warning;  // each warning of CheckBodiesApart

  /// Throws ConfigError naming the field.
  void Validate() const;
};

/// Frames of a scenario: floor(duration_s · rate_hz) frames at t = k / rate_hz (at least one).
int NumFrames(const dataset::Scenario& scenario);

/// Every check GenerateSequence makes before it writes anything: ValidateScenario,
/// CheckSceneTextures, with `audio` the room's T60 and CheckArrayInsideRoom, and CheckBodiesApart
/// on the planned motion, which is returned. Throws InputError; each warning of CheckBodiesApart
/// goes to `warning` (if set).
ScenarioMotion CheckScenario(const dataset::Scenario& scenario, bool audio,
                             const std::function<void(const std::string&)>& warning);

/// Writes the sequence of `scenario` into `dir` through dataset::SequenceWriter (nothing appears
/// at `dir` unless every file was written). Same scenario and seed, byte-identical files.
/// Throws InputError for an invalid scenario (the checks of CheckScenario) before anything is
/// written, IoError when `dir` exists without `overwrite` or cannot be written.
void GenerateSequence(const dataset::Scenario& scenario, const std::filesystem::path& dir,
                      const GenerateOptions& options = {});

}  // namespace doaslam::sim
