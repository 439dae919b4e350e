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
  DOASLAM_CHECK_OPTION(kOwner, fx, std::isfinite(fx) && fx > 0);
  DOASLAM_CHECK_OPTION(kOwner, fy, std::isfinite(fy) && fy > 0);
  DOASLAM_CHECK_OPTION(kOwner, cx, std::isfinite(cx));
  DOASLAM_CHECK_OPTION(kOwner, cy, std::isfinite(cy));
  for (double k : distortion) {
    if (!std::isfinite(k)) {
      throw ConfigError("PinholeCamera::distortion has a non-finite coefficient");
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
