// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Containment and consistency checks of scenarios.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "scenario_fields.hpp"

namespace doaslam::dataset {

namespace {

// The array's full scale is 116 dB SPL (ALGORITHMS.md §7.6); diffuse noise at 100 dB SPL has an RMS
// of 0.11 full scale, so even its 4.4-sigma peaks stay 6 dB below clipping.
constexpr double kMaxAmbient_dB_spl = 100.0;

std::string Num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// distance from a floor point to the nearest wall (negative outside)
double WallGap_m(const Eigen::Vector2d& xy, const RoomSpec& room) {
  return std::min({xy.x(), room.size_m.x() - xy.x(), xy.y(), room.size_m.y() - xy.y()});
}

}  // namespace

namespace detail {

std::string AudioRateRule(double fs_hz) {
  // the recording is written as WAV (whole hertz); the synthesis needs 250 Hz or more
  if (fs_hz >= kMinSampleRate_hz && fs_hz <= kMaxSampleRate_hz && fs_hz == std::round(fs_hz)) {
    return "";
  }
  return "must be a whole number of hertz in [" + Num(kMinSampleRate_hz) + ", " +
         Num(kMaxSampleRate_hz) + "]";
}

std::string AmbientRule(double ambient_dB_spl) {
  if (std::isfinite(ambient_dB_spl) && ambient_dB_spl <= kMaxAmbient_dB_spl) return "";
  return "must be at most " + Num(kMaxAmbient_dB_spl) + " dB SPL";
}

void CheckBodyInside(const MotionSpec& motion, const Eigen::Vector3d& size_m, const RoomSpec& room,
                     const std::string& where) {
  if (size_m.z() >= room.size_m.z()) {
    throw InputError(where + "height " + Num(size_m.z()) + " m does not fit under the ceiling");
  }
  // the footprint is a disc around the body centre
  const double radius_m = 0.5 * std::hypot(size_m.x(), size_m.y());
  for (std::size_t i = 0; i < motion.waypoints.size(); ++i) {
    const Eigen::Vector2d& xy = motion.waypoints[i].xy_m;
    if (WallGap_m(xy, room) < radius_m) {
      throw InputError(motion.where + "point " + std::to_string(i) + " (" + Num(xy.x()) + ", " +
                       Num(xy.y()) + ") puts the body (footprint radius " + Num(radius_m) +
                       " m) through a wall of the " + Num(room.size_m.x()) + " x " +
                       Num(room.size_m.y()) + " m room");
    }
  }
}

void CheckClutterInside(const ClutterSpec& c, const RoomSpec& room, const std::string& where) {
  if (c.kind == ClutterKind::kPoster) {
    double length_m = 0.0;
    if (c.wall == "x=0" || c.wall == "x=Lx") {
      length_m = room.size_m.y();
    } else if (c.wall == "y=0" || c.wall == "y=Ly") {
      length_m = room.size_m.x();
    } else {
      throw InputError(where + "wall: unknown wall '" + c.wall + "' (known: x=0, x=Lx, y=0, y=Ly)");
    }
    const double u = c.position_m.x(), z = c.position_m.y();
    if (u - 0.5 * c.size_m.x() < 0.0 || u + 0.5 * c.size_m.x() > length_m ||
        z - 0.5 * c.size_m.z() < 0.0 || z + 0.5 * c.size_m.z() > room.size_m.z()) {
      throw InputError(where + "the poster does not fit on wall " + c.wall);
    }
    return;
  }
  if (c.size_m.z() > room.size_m.z()) {
    throw InputError(where + "height " + Num(c.size_m.z()) + " m exceeds the room height");
  }
  // pillars by their disc, boxes and shelves by their turned corners
  std::vector<Eigen::Vector2d> outline;
  if (c.kind == ClutterKind::kPillar) {
    const double r = 0.5 * c.size_m.x();
    outline = {{c.position_m.x() - r, c.position_m.y() - r},
               {c.position_m.x() + r, c.position_m.y() + r}};
  } else {
    const Eigen::Rotation2Dd R(c.yaw_deg * std::numbers::pi / 180.0);
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        outline.push_back(c.position_m + R * Eigen::Vector2d(sx * c.size_m.x(), sy * c.size_m.y()));
      }
    }
  }
  for (const auto& p : outline) {
    if (WallGap_m(p, room) < -1e-9) {
      throw InputError(where + "position (" + Num(c.position_m.x()) + ", " + Num(c.position_m.y()) +
                       ") puts the " + ToString(c.kind) + " through a wall");
    }
  }
}

}  // namespace detail

void ValidateScenario(const Scenario& s) {
  const std::string what = "scenario '" + s.name + "': ";
  if (!(std::isfinite(s.duration_s) && s.duration_s > 0.0 &&
        s.duration_s <= detail::kMaxDuration_s)) {
    throw InputError(what + "duration_s = " + Num(s.duration_s) + " must lie in (0, " +
                     Num(detail::kMaxDuration_s) + "] s");
  }
  const CameraSpec& c = s.camera;
  if (c.width < 16 || c.width > 4096 || c.height < 16 || c.height > 4096) {
    throw InputError(what + "camera " + std::to_string(c.width) + " x " + std::to_string(c.height) +
                     " must be 16 to 4096 pixels on each side");
  }
  if (!(c.fovy_deg >= 5.0 && c.fovy_deg <= 150.0)) {
    throw InputError(what + "camera fovy_deg = " + Num(c.fovy_deg) + " must lie in [5, 150]");
  }
  if (!(c.rate_hz > 0.0) || s.duration_s * c.rate_hz < 1.0) {
    throw InputError(what + "duration_s x camera rate_hz must give at least one frame");
  }
  const double fs_hz = s.audio.sample_rate_hz;
  if (const std::string rule = detail::AudioRateRule(fs_hz); !rule.empty()) {
    throw InputError(what + "audio sample_rate_hz = " + Num(fs_hz) + " " + rule);
  }
  const double ambient = s.audio.ambient_db_spl;
  if (const std::string rule = detail::AmbientRule(ambient); !rule.empty()) {
    throw InputError(what + "audio ambient_db_spl = " + Num(ambient) + " " + rule);
  }
  for (const auto& robot : s.robots) {
    detail::CheckBodyInside(robot.motion, robot.size_m, s.room, robot.motion.where);
  }
  detail::CheckBodyInside(s.rig.motion, s.rig.size_m, s.room, s.rig.motion.where);
}

}  // namespace doaslam::dataset
