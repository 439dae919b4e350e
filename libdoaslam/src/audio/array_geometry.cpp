// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/audio/array_geometry.hpp"

#include <string>

#include "doaslam/error.hpp"

namespace doaslam {

void ArrayGeometry::Validate() const {
  if (mic_positions_m.cols() < 2) {
    throw ConfigError("ArrayGeometry '" + name + "' has " + std::to_string(mic_positions_m.cols()) +
                      " microphone(s); at least 2 are needed");
  }
  // an array, not a network of distant microphones: the far-field model needs that
  if (!mic_positions_m.allFinite() || mic_positions_m.cwiseAbs().maxCoeff() > 10.0) {
    throw ConfigError("ArrayGeometry '" + name +
                      "' has a microphone coordinate that is not finite or beyond 10 m");
  }
  for (Eigen::Index i = 0; i < mic_positions_m.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < mic_positions_m.cols(); ++j) {
      if ((mic_positions_m.col(i) - mic_positions_m.col(j)).norm() < 1e-6) {
        throw ConfigError("ArrayGeometry '" + name + "': microphones " + std::to_string(i) +
                          " and " + std::to_string(j) + " coincide");
      }
    }
  }
}

ArrayGeometry AzureKinectArray() {
  ArrayGeometry array{.name = "azure-kinect", .mic_positions_m = Eigen::Matrix3Xd(3, 7)};
  array.mic_positions_m << 0.0, 0.0, 0.03464, 0.03464, 0.0, -0.03464, -0.03464,  //
      0.0, 0.040, 0.020, -0.020, -0.040, -0.020, 0.020,                          //
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  return array;
}

Eigen::Isometry3d AzureKinectCamFromArray() {
  Eigen::Isometry3d cam_from_array = Eigen::Isometry3d::Identity();
  cam_from_array.linear() << 0, -1, 0,  //
      0, 0, -1,                         //
      1, 0, 0;
  cam_from_array.translation() = Eigen::Vector3d(0.0, -0.074, 0.0);
  return cam_from_array;
}

ArrayGeometry BuiltinArray(const std::string& name) {
  if (name == "azure-kinect") return AzureKinectArray();
  throw InputError("unknown built-in array '" + name + "' (known: azure-kinect)");
}

}  // namespace doaslam
