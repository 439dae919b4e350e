// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/azimuth_projection.hpp"

#include <cmath>

namespace doaslam {

namespace {
constexpr double kMinForward = 1e-6;  // a direction must have this much +z in the camera frame
}  // namespace

Eigen::Vector3d DirectionInArray(double azimuth_rad, double elevation_rad) {
  return {std::cos(azimuth_rad) * std::cos(elevation_rad),
          std::sin(azimuth_rad) * std::cos(elevation_rad), std::sin(elevation_rad)};
}

AzimuthProjector::AzimuthProjector(const PinholeCamera& camera, const Eigen::Isometry3d& cam_from_array)
    : camera_(camera), cam_from_array_(cam_from_array) {
  camera_.Validate();
}

std::optional<Eigen::Vector2d> AzimuthProjector::FarFieldPixel(double azimuth_rad, double elevation_rad) const {
  // a point at infinity along the ray: only the rotation matters, u = cx + fx d_x / d_z
  const Eigen::Vector3d d_in_cam = cam_from_array_.linear() * DirectionInArray(azimuth_rad, elevation_rad);
  if (d_in_cam.z() < kMinForward) return std::nullopt;
  return camera_.Project(d_in_cam);
}

std::optional<double> AzimuthProjector::FarFieldColumn(double azimuth_rad, double elevation_rad) const {
  const auto uv = FarFieldPixel(azimuth_rad, elevation_rad);
  return uv ? std::optional<double>(uv->x()) : std::nullopt;
}

std::optional<double> AzimuthProjector::ColumnAtDepth(double azimuth_rad, double depth_m,
                                                      double elevation_rad) const {
  // p(rho) = o + rho d in the camera frame; choose rho >= 0 with p_z = depth_m
  const Eigen::Vector3d o_in_cam = cam_from_array_.translation();
  const Eigen::Vector3d d_in_cam = cam_from_array_.linear() * DirectionInArray(azimuth_rad, elevation_rad);
  if (!(depth_m > 0.0) || std::abs(d_in_cam.z()) < kMinForward) return std::nullopt;
  const double rho = (depth_m - o_in_cam.z()) / d_in_cam.z();
  if (rho < 0.0) return std::nullopt;
  const Eigen::Vector3d p_in_cam = o_in_cam + rho * d_in_cam;
  return camera_.cx + camera_.fx * p_in_cam.x() / p_in_cam.z();
}

}  // namespace doaslam
