// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/mic_directivity.hpp"

#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam::sim {

std::string ToString(MicType type) {
  switch (type) {
    case MicType::kOmni: return "omni";
    case MicType::kSubcardioid: return "subcardioid";
    case MicType::kCardioid: return "cardioid";
    case MicType::kHypercardioid: return "hypercardioid";
    case MicType::kBidirectional: return "bidirectional";
  }
  DOASLAM_ASSERT(false, "unhandled MicType");
}

MicType ParseMicType(const std::string& name) {
  for (MicType t : {MicType::kOmni, MicType::kSubcardioid, MicType::kCardioid,
                    MicType::kHypercardioid, MicType::kBidirectional}) {
    if (ToString(t) == name) return t;
  }
  throw InputError(
      "mic type '" + name +
      "' is unknown (known: omni, subcardioid, cardioid, hypercardioid, bidirectional)");
}

double DirectivityRho(MicType type) {
  switch (type) {
    case MicType::kOmni: return 1.0;
    case MicType::kSubcardioid: return 0.75;
    case MicType::kCardioid: return 0.5;
    case MicType::kHypercardioid: return 0.25;
    case MicType::kBidirectional: return 0.0;
  }
  DOASLAM_ASSERT(false, "unhandled MicType");
}

Eigen::Vector3d LookDirection(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::cos(azimuth_rad),
          std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad)};
}

}  // namespace doaslam::sim
