// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace doaslam {

/// Microphone positions in the array frame (x forward, y left, z up), metres; column i is channel i.
struct ArrayGeometry {
  std::string name;                    // e.g. "azure-kinect"
  Eigen::Matrix3Xd mic_positions_m;    // 3 x M

  int NumMics() const { return static_cast<int>(mic_positions_m.cols()); }

  /// Throws ConfigError: fewer than 2 microphones, a non-finite coordinate, or two coincident mics.
  void Validate() const;
};

/// The Azure Kinect DK's 7-microphone array: channel 0 at the centre, channels 1–6 on a 40 mm circle
/// at (0, 40), (34.64, 20), (34.64, −20), (0, −40), (−34.64, −20), (−34.64, 20) mm, z = 0.
ArrayGeometry AzureKinectArray();

/// Pose of the Azure Kinect array frame in the colour camera's optical frame: array centre 74 mm
/// above the camera (AcousticFusion), array x (forward) along the optical axis, y (left) = −x_cam,
/// z (up) = −y_cam. Maps p_in_array to p_in_cam.
Eigen::Isometry3d AzureKinectCamFromArray();

/// Built-in geometry by name ("azure-kinect"); throws InputError for an unknown name.
ArrayGeometry BuiltinArray(const std::string& name);

}  // namespace doaslam
