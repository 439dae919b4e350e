// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Simulation scenarios (docs/SCENARIOS.md): a shoebox room with clutter, moving robots and an
// observer rig carrying the camera and the microphone array.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "doaslam/audio/array_geometry.hpp"

namespace doaslam::dataset {

/// Seeded procedural pattern of a surface (the odometry needs features on every surface).
enum class TextureKind { kPlain, kChecker, kNoise, kBlocks };
std::string ToString(TextureKind kind);
TextureKind ParseTextureKind(const std::string& text);  // throws InputError

/// Colour and texture of a surface.
struct SurfaceLook {
  Eigen::Vector3d rgb{0.6, 0.6, 0.6};          // base colour, each in [0, 1]
  TextureKind texture = TextureKind::kBlocks;  // procedural pattern
  std::filesystem::path png;                   // image file replacing the pattern; empty = none
  double tile_m = 1.0;                         // texture period on walls, floor and ceiling, m
  bool operator==(const SurfaceLook&) const = default;
};

struct RoomSpec {
  Eigen::Vector3d size_m{6.0, 5.0, 3.0};  // Lx, Ly, Lz; origin at a floor corner, z up
  SurfaceLook walls{.rgb = {0.75, 0.72, 0.65}, .tile_m = 1.5};  // the four walls
  SurfaceLook floor{.rgb = {0.45, 0.4, 0.35}, .texture = TextureKind::kNoise};
  SurfaceLook ceiling{.rgb = {0.9, 0.9, 0.9}, .texture = TextureKind::kNoise, .tile_m = 2.0};
  std::optional<double> t60_s = 0.4;  // uniform Sabine T60, s; exclusive with absorption
  std::optional<std::array<double, 6>> absorption;  // energy absorption per wall x=0..z=Lz
  bool operator==(const RoomSpec&) const = default;
};

enum class ClutterKind { kBox, kShelf, kPillar, kPoster };
std::string ToString(ClutterKind kind);

/// Static scenery. Boxes, shelves (open towards their +x) and pillars stand on the floor at
/// position_m (x, y); posters hang on the wall named by `wall` with their centre at position_m
/// (along the wall, height).
struct ClutterSpec {
  ClutterKind kind = ClutterKind::kBox;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // see above
  double yaw_deg = 0.0;                                  // boxes and shelves
  Eigen::Vector3d size_m{0.5, 0.5, 0.5};  // box/shelf x, y, z; pillar d, d, height; poster w, -, h
  std::string wall;                       // posters: "x=0", "x=Lx", "y=0" or "y=Ly"
  SurfaceLook look;
  bool operator==(const ClutterSpec&) const = default;
};

/// One timed waypoint of a planar motion.
struct Waypoint {
  double t_s = 0.0;                                // time, s
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();  // floor position, m
  std::optional<double> yaw_deg;                   // heading; unset = direction of travel
  bool operator==(const Waypoint&) const = default;
};

enum class MotionKind { kStatic, kWaypoints, kPath, kRandomWalk };
std::string ToString(MotionKind kind);

/// Planar motion on the floor. Corners are rounded over ±corner_s (docs/SCENARIOS.md), so the
/// body stays inside the convex hull of its waypoints.
struct MotionSpec {
  MotionKind kind = MotionKind::kStatic;
  std::vector<Waypoint> waypoints;  // kStatic: one; kWaypoints: timed; kPath: t_s unused
  double speed_mps = 0.3;           // kPath and kRandomWalk
  double start_s = 0.0;             // kPath: departure time
  bool loop = false;                // kPath: return to the first point and repeat
  double turn_std_deg = 40.0;       // kRandomWalk: heading diffusion per sqrt(second)
  double clearance_m = 0.3;         // kRandomWalk: gap kept to walls, clutter and other bodies
  std::uint64_t seed = 0;           // kRandomWalk: mixed with the scenario seed
  double corner_s = 0.4;            // half-width of the corner rounding, s
  std::string where;                // "<file>:<line>: <key>: " of the motion, for messages
  bool operator==(const MotionSpec&) const = default;
};

enum class RobotModel { kSparkT, kAgv, kBox, kCylinder };
std::string ToString(RobotModel model);  // "spark-t", "agv", "box", "cylinder"

enum class SoundProfile { kSilent, kSmallWheeled, kLargeWheeled };
std::string ToString(SoundProfile profile);

struct RobotSpec {
  std::string name;                          // free text
  RobotModel model = RobotModel::kSparkT;    // body shape
  Eigen::Vector3d size_m{0.34, 0.28, 0.36};  // bounding box x (forward), y, z
  SurfaceLook look;                          // body colour and texture
  SoundProfile sound = SoundProfile::kSmallWheeled;
  MotionSpec motion;
  bool operator==(const RobotSpec&) const = default;
};

/// The observer: a mobile base carrying the camera and, through cam_from_array, the array.
struct RigSpec {
  Eigen::Vector3d size_m{0.5, 0.4, 0.4};  // footprint and height of the base (not rendered)
  double camera_height_m = 0.5;           // optical centre above the floor, m
  double camera_pitch_deg = 0.0;          // downward tilt of the optical axis, degrees
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();  // T_cam_array
  MotionSpec motion;
  std::string array_where;  // "<file>:<line>: rig.T_cam_array: " (or of rig:), for messages
  bool operator==(const RigSpec& o) const {
    return size_m == o.size_m && camera_height_m == o.camera_height_m &&
           camera_pitch_deg == o.camera_pitch_deg &&
           cam_from_array.matrix() == o.cam_from_array.matrix() && motion == o.motion &&
           array_where == o.array_where;
  }
};

struct CameraSpec {
  int width = 640;              // pixels
  int height = 480;             // pixels
  double fovy_deg = 60.0;       // vertical field of view; fy = (H/2)/tan(fovy/2) (ALGORITHMS §7.8)
  double rate_hz = 30.0;        // frames per second
  double depth_scale = 1000.0;  // depth PNG units per metre (millimetres, FORMAT.md)
  bool depth_noise = false;     // Kinect-like noise and dropout (ALGORITHMS.md §7.8)
  bool operator==(const CameraSpec&) const = default;
};

struct AudioSpec {
  double sample_rate_hz = 16000.0;  // Hz
  double ambient_db_spl = 30.0;     // diffuse background level per microphone, dB SPL
  bool sensor_noise = true;         // microphone self-noise (ALGORITHMS.md §7.6)
  bool operator==(const AudioSpec&) const = default;
};

struct Scenario {
  std::string name;          // sequence name
  double duration_s = 10.0;  // > 0
  std::uint64_t seed = 1;    // every random choice derives from it
  RoomSpec room;
  std::vector<ClutterSpec> clutter;
  std::vector<RobotSpec> robots;  // robot i is object id i + 1
  RigSpec rig;
  CameraSpec camera;
  AudioSpec audio;
  std::string source_text;  // the YAML text it was read from
  std::string source_name;  // file path or "builtin:<name>"
  bool operator==(const Scenario&) const = default;
};

/// Reads a scenario file strictly: unknown keys, wrong types and impossible values (bodies or
/// waypoints outside the room, a camera MuJoCo cannot render) are InputErrors "<file>:<line>: key".
/// Relative PNG paths are resolved against the file's folder.
Scenario ReadScenario(const std::filesystem::path& file);

/// Parses scenario YAML text; `source_name` stands for the file in messages.
Scenario ParseScenario(const std::string& text, const std::string& source_name,
                       const std::filesystem::path& base_dir);

/// Names of the built-in scenarios, and their YAML text (throws InputError for an unknown name).
std::vector<std::string> BuiltinScenarioNames();
std::string BuiltinScenarioText(const std::string& name);
Scenario BuiltinScenario(const std::string& name);

/// Re-checks a scenario after programmatic edits (duration, camera size): throws InputError.
void ValidateScenario(const Scenario& scenario);

}  // namespace doaslam::dataset
