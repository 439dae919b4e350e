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
  /// Throws ConfigError for a rate outside [kMinSampleRate_hz, kMaxSampleRate_hz] or no channel.
  void Validate() const;
  bool operator==(const AudioFormat&) const = default;
};

/// Depth PNG units per metre: TUM's 5000 and millimetres' 1000 lie well inside; below one unit
/// per metre a depth is not resolved to the metre, above 1e6 16-bit depth ends at 6.5 cm.
inline constexpr double kMinDepthScale = 1.0;
inline constexpr double kMaxDepthScale = 1e6;

/// Contents of calibration.yaml.
struct Calibration {
  PinholeCamera camera;                 // colour camera; depth is registered to it
  double depth_scale = 5000.0;          // depth PNG value per metre, in [kMin, kMaxDepthScale]
  // sigma of a depth's disparity bf/depth at the odometry's virtual baseline, in (0, 100] px:
  // how far the odometry trusts the depths against the pixels (ALGORITHMS.md §6.4). 1 px suits a
  // Kinect-class sensor whose depth and colour images are not synchronised (TUM RGB-D)
  double depth_disparity_sigma_px = 1.0;
  std::optional<AudioFormat> audio;     // present when the sequence has audio
  std::optional<ArrayGeometry> array;   // microphone array in its own frame
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();  // T_cam_array

  /// Throws ConfigError for impossible values (via PinholeCamera/ArrayGeometry/AudioFormat::
  /// Validate), a depth scale outside [kMinDepthScale, kMaxDepthScale], a disparity sigma outside
  /// (0, 100] px, a channel count that differs from the array, or a non-rigid or non-finite T. Its
  /// Field() is the key path of the value in calibration.yaml ("camera.fx", "audio.channels",
  /// "array"), so that the reader reports the key's line.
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
