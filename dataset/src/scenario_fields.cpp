// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "scenario_fields.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "doaslam/error.hpp"

namespace doaslam::dataset {

std::string ToString(TextureKind kind) {
  switch (kind) {
    case TextureKind::kPlain: return "plain";
    case TextureKind::kChecker: return "checker";
    case TextureKind::kNoise: return "noise";
    case TextureKind::kBlocks: return "blocks";
  }
  return "?";
}

TextureKind ParseTextureKind(const std::string& text) {
  for (auto kind :
       {TextureKind::kPlain, TextureKind::kChecker, TextureKind::kNoise, TextureKind::kBlocks}) {
    if (ToString(kind) == text) return kind;
  }
  throw InputError("unknown texture '" + text + "' (known: plain, checker, noise, blocks)");
}

std::string ToString(ClutterKind kind) {
  switch (kind) {
    case ClutterKind::kBox: return "box";
    case ClutterKind::kShelf: return "shelf";
    case ClutterKind::kPillar: return "pillar";
    case ClutterKind::kPoster: return "poster";
  }
  return "?";
}

std::string ToString(MotionKind kind) {
  switch (kind) {
    case MotionKind::kStatic: return "static";
    case MotionKind::kWaypoints: return "waypoints";
    case MotionKind::kPath: return "path";
    case MotionKind::kRandomWalk: return "random_walk";
  }
  return "?";
}

std::string ToString(RobotModel model) {
  switch (model) {
    case RobotModel::kSparkT: return "spark-t";
    case RobotModel::kAgv: return "agv";
    case RobotModel::kBox: return "box";
    case RobotModel::kCylinder: return "cylinder";
  }
  return "?";
}

std::string ToString(SoundProfile profile) {
  switch (profile) {
    case SoundProfile::kSilent: return "silent";
    case SoundProfile::kSmallWheeled: return "small-wheeled";
    case SoundProfile::kLargeWheeled: return "large-wheeled";
  }
  return "?";
}

namespace detail {

double PositiveAtMost(const YamlNode& node, double max, const char* unit) {
  const double v = node.Double();
  if (!(v > 0.0 && v <= max)) {
    std::ostringstream os;
    os << "expected a positive number of at most " << max << " " << unit;
    throw InputError(node.Where() + os.str());
  }
  return v;
}

namespace {

double PositiveAt(const YamlNode& node, std::string_view key) {
  const auto child = node.Child(key);
  const double v = child.Double();
  if (!(v > 0.0)) throw InputError(child.Where() + "expected a positive number");
  return v;
}

double SpeedAt(const YamlNode& node, std::string_view key) {
  return PositiveAtMost(node.Child(key), kMaxSpeed_mps, "m/s");
}

Eigen::Vector2d Point(const YamlNode& node) {
  const auto v = node.Doubles(2);
  return {v[0], v[1]};
}

std::vector<Waypoint> ReadWaypoints(const YamlNode& node) {
  std::vector<Waypoint> waypoints;
  for (const auto& item : node.Items()) {
    const auto v = item.Doubles(0);
    if (v.size() != 3 && v.size() != 4) {
      throw InputError(item.Where() + "expected [t_s, x_m, y_m] or [t_s, x_m, y_m, yaw_deg]");
    }
    Waypoint w{.t_s = v[0], .xy_m = {v[1], v[2]}};
    if (v.size() == 4) w.yaw_deg = v[3];
    if (!waypoints.empty() && !(w.t_s > waypoints.back().t_s)) {
      throw InputError(item.Where() + "waypoint times must strictly increase");
    }
    if (!(std::abs(w.t_s) <= kMaxDuration_s)) {
      throw InputError(item.Where() + "waypoint time " + std::to_string(w.t_s) +
                       " s must lie within " + std::to_string(static_cast<int>(kMaxDuration_s)) +
                       " s of the start");
    }
    if (!waypoints.empty()) {
      const Waypoint& last = waypoints.back();
      const double speed_mps = (w.xy_m - last.xy_m).norm() / (w.t_s - last.t_s);
      if (speed_mps > kMaxSpeed_mps) {
        throw InputError(item.Where() + "reaching this waypoint takes " +
                         std::to_string(speed_mps) + " m/s; at most " +
                         std::to_string(static_cast<int>(kMaxSpeed_mps)) + " m/s");
      }
    }
    if (!waypoints.empty() && w.yaw_deg.has_value() != waypoints.front().yaw_deg.has_value()) {
      throw InputError(item.Where() + "give a yaw for every waypoint or for none");
    }
    waypoints.push_back(w);
  }
  if (waypoints.empty()) throw InputError(node.Where() + "at least one waypoint is needed");
  return waypoints;
}

}  // namespace

MotionSpec ReadMotion(const YamlNode& node) {
  node.RequireMap({"static", "waypoints", "path", "random_walk", "corner_s"});
  MotionSpec m;
  m.where = node.Where();
  int count = 0;
  for (const char* key : {"static", "waypoints", "path", "random_walk"}) count += node.Has(key);
  if (count != 1) {
    throw InputError(node.Where() + "give exactly one of static, waypoints, path, random_walk");
  }
  if (node.Has("corner_s")) {
    const auto c = node.Child("corner_s");
    m.corner_s = c.Double();
    if (m.corner_s < 0.0) throw InputError(c.Where() + "expected a number >= 0");
  }
  if (node.Has("static")) {
    const auto s = node.Child("static");
    s.RequireMap({"position_m", "yaw_deg"});
    m.kind = MotionKind::kStatic;
    m.waypoints = {{.xy_m = Point(s.Child("position_m")),
                    .yaw_deg = s.Has("yaw_deg") ? s.Double("yaw_deg") : 0.0}};
  } else if (node.Has("waypoints")) {
    m.kind = MotionKind::kWaypoints;
    m.waypoints = ReadWaypoints(node.Child("waypoints"));
  } else if (node.Has("path")) {
    const auto p = node.Child("path");
    p.RequireMap({"points", "speed_mps", "start_s", "loop"});
    m.kind = MotionKind::kPath;
    for (const auto& item : p.Child("points").Items()) {
      const Eigen::Vector2d xy = Point(item);
      if (!m.waypoints.empty() && (xy - m.waypoints.back().xy_m).norm() < 1e-3) {
        throw InputError(item.Where() + "consecutive path points must differ");
      }
      m.waypoints.push_back({.xy_m = xy});
    }
    if (m.waypoints.size() < 2) throw InputError(p.Where() + "a path needs at least two points");
    m.speed_mps = SpeedAt(p, "speed_mps");
    if (p.Has("start_s")) {
      const auto start = p.Child("start_s");
      m.start_s = start.Double();
      if (!(std::abs(m.start_s) <= kMaxDuration_s)) {
        throw InputError(start.Where() + "must lie within " +
                         std::to_string(static_cast<int>(kMaxDuration_s)) + " s of the start");
      }
    }
    if (p.Has("loop")) m.loop = p.Child("loop").Bool();
  } else {
    const auto r = node.Child("random_walk");
    r.RequireMap({"start_m", "yaw_deg", "speed_mps", "turn_std_deg", "clearance_m", "seed"});
    m.kind = MotionKind::kRandomWalk;
    m.waypoints = {{.xy_m = Point(r.Child("start_m")),
                    .yaw_deg = r.Has("yaw_deg") ? r.Double("yaw_deg") : 0.0}};
    if (r.Has("speed_mps")) m.speed_mps = SpeedAt(r, "speed_mps");
    if (r.Has("turn_std_deg")) m.turn_std_deg = PositiveAt(r, "turn_std_deg");
    if (r.Has("clearance_m")) m.clearance_m = PositiveAt(r, "clearance_m");
    if (r.Has("seed")) {
      const auto seed = r.Child("seed");
      if (seed.Integer() < 0) throw InputError(seed.Where() + "expected an integer >= 0");
      m.seed = static_cast<std::uint64_t>(seed.Integer());
    }
  }
  return m;
}

CameraSpec ReadCameraSpec(const YamlNode& node) {
  node.RequireMap({"width", "height", "fovy_deg", "fx", "fy", "cx", "cy", "rate_hz", "depth_scale",
                   "depth_noise"});
  CameraSpec c;
  for (const char* key : {"width", "height"}) {
    if (!node.Has(key)) continue;
    const auto child = node.Child(key);
    const long long v = child.Integer();
    if (v < 16 || v > 4096) throw InputError(child.Where() + "expected 16 to 4096 pixels");
    (std::string_view(key) == "width" ? c.width : c.height) = static_cast<int>(v);
  }
  const bool pinhole = node.Has("fx") || node.Has("fy") || node.Has("cx") || node.Has("cy");
  if (pinhole && node.Has("fovy_deg")) {
    throw InputError(node.Child("fovy_deg").Where() + "give either fovy_deg or fx, fy, cx, cy");
  }
  if (node.Has("fovy_deg")) {
    const auto f = node.Child("fovy_deg");
    c.fovy_deg = f.Double();
    if (!(c.fovy_deg >= 5.0 && c.fovy_deg <= 150.0)) {
      throw InputError(f.Where() + "expected a vertical field of view in [5, 150] degrees");
    }
  }
  if (pinhole) {
    const double fx = PositiveAt(node, "fx"), fy = PositiveAt(node, "fy");
    const double cx = node.Double("cx"), cy = node.Double("cy");
    // MuJoCo 2.2.2 renders square pixels with a centred principal point (ALGORITHMS.md §7.8)
    if (std::abs(fx - fy) > 1e-9 * fy) {
      throw InputError(node.Child("fx").Where() + "fx must equal fy (square pixels)");
    }
    if (std::abs(cx - 0.5 * (c.width - 1)) > 1e-6) {
      throw InputError(node.Child("cx").Where() +
                       "cx must be (width - 1) / 2 = " + std::to_string(0.5 * (c.width - 1)));
    }
    if (std::abs(cy - 0.5 * (c.height - 1)) > 1e-6) {
      throw InputError(node.Child("cy").Where() +
                       "cy must be (height - 1) / 2 = " + std::to_string(0.5 * (c.height - 1)));
    }
    c.fovy_deg = 2.0 * std::atan(0.5 * c.height / fy) * 180.0 / std::numbers::pi;
    if (!(c.fovy_deg >= 5.0 && c.fovy_deg <= 150.0)) {
      throw InputError(node.Child("fy").Where() + "fy gives a field of view outside [5, 150] deg");
    }
  }
  if (node.Has("rate_hz")) {
    c.rate_hz = PositiveAt(node, "rate_hz");
    if (c.rate_hz > 1000.0) throw InputError(node.Child("rate_hz").Where() + "at most 1000 Hz");
  }
  if (node.Has("depth_scale")) c.depth_scale = PositiveAt(node, "depth_scale");
  if (node.Has("depth_noise")) c.depth_noise = node.Child("depth_noise").Bool();
  return c;
}

}  // namespace detail

}  // namespace doaslam::dataset
