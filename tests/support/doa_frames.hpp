// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Hand-made DOA frames on the DOA methods' candidate grid, for the fusion tests.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "doaslam/doa/doa_localizer.hpp"

namespace doaslam::testing {

inline constexpr int kNumAzimuths = 72;
inline constexpr double kAzimuthStepDeg = 5.0;

/// The DOA methods' 72 candidate azimuths, radians: theta_i = -180 + 5 (i + 1) deg, i = 0..71.
inline Eigen::VectorXd AzimuthGrid() {
  Eigen::VectorXd az(kNumAzimuths);
  for (int i = 0; i < kNumAzimuths; ++i) {
    az(i) = (-180.0 + kAzimuthStepDeg * (i + 1)) * std::numbers::pi / 180.0;
  }
  return az;
}

/// A frame with one peak at azimuth_rad: weight 1 at the nearest grid azimuth, 0.001 elsewhere.
inline DoaFrame PeakAt(double azimuth_rad) {
  DoaFrame f{.weights = Eigen::VectorXf::Constant(kNumAzimuths, 0.001f)};
  const double deg = azimuth_rad * 180.0 / std::numbers::pi;
  const long i = std::lround((deg + 180.0) / kAzimuthStepDeg) - 1;
  f.weights((i % kNumAzimuths + kNumAzimuths) % kNumAzimuths) = 1.0f;  // -180 deg is +180 deg
  f.peaks.push_back({azimuth_rad, 1.0});
  return f;
}

}  // namespace doaslam::testing
