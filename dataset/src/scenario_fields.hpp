// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Pieces of the scenario reader: motions, camera and the room-containment checks.
#pragma once

#include <string>

#include "doaslam/dataset/scenario.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset::detail {

/// `motion:` with exactly one of static, waypoints, path, random_walk (and optional corner_s).
MotionSpec ReadMotion(const YamlNode& node);

/// `camera:` with fovy_deg or fx/fy/cx/cy; rejects intrinsics MuJoCo 2.2.2 cannot render.
CameraSpec ReadCameraSpec(const YamlNode& node);

/// Throws InputError "<where>..." when a body of `size_m` leaves the room at a waypoint (the
/// rounded path stays in the convex hull of the waypoints, so checking them suffices).
void CheckBodyInside(const MotionSpec& motion, const Eigen::Vector3d& size_m, const RoomSpec& room,
                     const std::string& where);

/// Throws InputError "<where>..." when clutter does not fit in the room or on its wall.
void CheckClutterInside(const ClutterSpec& clutter, const RoomSpec& room, const std::string& where);

}  // namespace doaslam::dataset::detail
