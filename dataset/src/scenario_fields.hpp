// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Pieces of the scenario reader: motions, camera and the room-containment checks.
#pragma once

#include <string>

#include "doaslam/dataset/scenario.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset::detail {

// Bounds of what the simulator is built for: indoor robots and observers move at walking pace or
// a little faster, and a sequence lasts at most an hour. (How many robots and clutter items a
// scene can have is the renderer's texture budget, sim::CheckSceneTextures.)
inline constexpr double kMaxSpeed_mps = 10.0;
inline constexpr double kMaxDuration_s = 3600.0;
inline constexpr double kMaxT60_s = 10.0;

/// The number at `node`, which must lie in (0, max]; `unit` ends the message ("m/s").
double PositiveAtMost(const YamlNode& node, double max, const char* unit);

/// `motion:` with exactly one of static, waypoints, path, random_walk (and optional corner_s).
MotionSpec ReadMotion(const YamlNode& node);

/// `camera:` with fovy_deg or fx/fy/cx/cy; rejects intrinsics MuJoCo 2.2.2 cannot render.
CameraSpec ReadCameraSpec(const YamlNode& node);

/// What an audio rate or ambient level must be (after the value in a message), or "" when it is.
std::string AudioRateRule(double fs_hz);
std::string AmbientRule(double ambient_dB_spl);

/// Throws InputError "<where>..." when a body of `size_m` leaves the room at a waypoint (the
/// rounded path stays in the convex hull of the waypoints, so checking them suffices).
void CheckBodyInside(const MotionSpec& motion, const Eigen::Vector3d& size_m, const RoomSpec& room,
                     const std::string& where);

/// Throws InputError "<where>..." when clutter does not fit in the room or on its wall.
void CheckClutterInside(const ClutterSpec& clutter, const RoomSpec& room, const std::string& where);

}  // namespace doaslam::dataset::detail
