// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam::dataset {

/// Sample format of audio.wav as the calibration states it.
struct AudioFormat {
  double sample_rate_hz = 16000.0;
  int channels = 7;
  bool operator==(const AudioFormat&) const = default;
};

/// Contents of calibration.yaml.
struct Calibration {
  PinholeCamera camera;                 // colour camera; depth is registered to it
  double depth_scale = 5000.0;          // depth PNG value per metre
  std::optional<AudioFormat> audio;     // present when the sequence has audio
  std::optional<ArrayGeometry> array;   // microphone array in its own frame
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();  // T_cam_array

  /// Throws ConfigError for impossible values (via PinholeCamera/ArrayGeometry::Validate), a
  /// non-positive depth scale, a channel count that differs from the array, or a non-rigid T.
  void Validate() const;
};

/// Reads calibration.yaml strictly: unknown keys, missing keys and bad values are InputErrors
/// naming "<file>:<line>: <key>".
Calibration ReadCalibration(const std::filesystem::path& file);

/// Reads the `array:` block of a geometry file (a calibration.yaml, or a file holding only that
/// block). Throws InputError naming file:line when the block is missing or malformed.
ArrayGeometry ReadArrayGeometry(const std::filesystem::path& file);

/// Writes calibration.yaml (exact numbers, atomically).
void WriteCalibration(const std::filesystem::path& file, const Calibration& calibration);

/// Calibration for a plain TUM RGB-D folder without calibration.yaml, chosen by folder name:
/// "freiburg1"/"fr1", "freiburg2"/"fr2", "freiburg3"/"fr3" give the benchmark's published
/// intrinsics; anything else the ROS default 525/525/319.5/239.5. `note` says which was chosen and
/// is a warning for the ROS default.
Calibration TumDefaultCalibration(const std::filesystem::path& folder, std::string* note);

}  // namespace doaslam::dataset
