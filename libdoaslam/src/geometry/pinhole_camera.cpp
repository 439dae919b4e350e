// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/geometry/pinhole_camera.hpp"

#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam {

void PinholeCamera::Validate() const {
  constexpr const char* kOwner = "PinholeCamera";
  DOASLAM_CHECK_OPTION(kOwner, width, width > 0 && width <= 16384);
  DOASLAM_CHECK_OPTION(kOwner, height, height > 0 && height <= 16384);
  // focal lengths from a fisheye-wide 1 px to a telescope's 1e6 px; the principal point within
  // an image's size of the image
  DOASLAM_CHECK_RANGE(kOwner, fx, 1, 1e6);
  DOASLAM_CHECK_RANGE(kOwner, fy, 1, 1e6);
  DOASLAM_CHECK_RANGE(kOwner, cx, -width, 2.0 * width);
  DOASLAM_CHECK_RANGE(kOwner, cy, -height, 2.0 * height);
  for (std::size_t i = 0; i < distortion.size(); ++i) {
    if (!(std::abs(distortion[i]) <= 100.0)) {
      throw ConfigError("PinholeCamera::distortion[" + std::to_string(i) + "] = " +
                        ::doaslam::detail::ValueToString(distortion[i]) +
                        "; violated: finite and |k| <= 100");
    }
  }
}

bool PinholeCamera::HasDistortion() const {
  for (double k : distortion) {
    if (k != 0.0) return true;
  }
  return false;
}

Eigen::Vector2d PinholeCamera::Project(const Eigen::Vector3d& p_in_cam) const {
  return {cx + fx * p_in_cam.x() / p_in_cam.z(), cy + fy * p_in_cam.y() / p_in_cam.z()};
}

Eigen::Vector3d PinholeCamera::Unproject(const Eigen::Vector2d& uv, double depth_m) const {
  return {(uv.x() - cx) * depth_m / fx, (uv.y() - cy) * depth_m / fy, depth_m};
}

}  // namespace doaslam
