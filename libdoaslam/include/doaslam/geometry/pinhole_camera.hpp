// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <array>

#include <Eigen/Core>

namespace doaslam {

/// Pinhole camera with Brown–Conrady distortion (OpenCV order k1, k2, p1, p2, k3).
/// Optical frame: x right, y down, z forward; pixel (0, 0) is the centre of the top-left pixel.
struct PinholeCamera {
  int width = 640;                           // image width in pixels
  int height = 480;                          // image height in pixels
  double fx = 525.0;                         // focal length along x, pixels
  double fy = 525.0;                         // focal length along y, pixels
  double cx = 319.5;                         // principal point x, pixels
  double cy = 239.5;                         // principal point y, pixels
  std::array<double, 5> distortion{};        // k1, k2, p1, p2, k3

  /// Throws ConfigError naming the field when a value is impossible.
  void Validate() const;

  bool HasDistortion() const;

  /// Projects a point in the optical frame to (undistorted) pixel coordinates; requires z > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_in_cam) const;

  /// Back-projects an undistorted pixel with planar depth z (metres) into the optical frame.
  Eigen::Vector3d Unproject(const Eigen::Vector2d& uv, double depth_m) const;

  bool operator==(const PinholeCamera&) const = default;
};

}  // namespace doaslam
