// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/planar_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMinSpeed_mps = 1e-9;

}  // namespace

PlanarMotion::PlanarMotion(std::vector<dataset::Waypoint> waypoints, double corner_s)
    : waypoints_(std::move(waypoints)), corner_s_(corner_s) {
  if (waypoints_.empty()) throw InputError("PlanarMotion: at least one waypoint is needed");
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    if (!(waypoints_[i].t_s > waypoints_[i - 1].t_s)) {
      throw InputError("PlanarMotion: waypoint times must strictly increase");
    }
  }
  follow_heading_ = !waypoints_.front().yaw_deg.has_value();
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    if (waypoints_[i].yaw_deg.has_value() == follow_heading_) {
      throw InputError("PlanarMotion: waypoint " + std::to_string(i) +
                       (follow_heading_ ? " has a yaw but waypoint 0 has none"
                                        : " has no yaw but waypoint 0 has one") +
                       " (give yaw_deg on every waypoint or on none)");
    }
  }
  // heading per segment: its direction, or the nearest moving segment's when it stands still
  const std::size_t n = waypoints_.size();
  std::vector<int> moving;
  segment_yaw_rad_.assign(std::max<std::size_t>(n - 1, 1), 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = waypoints_[i + 1].xy_m - waypoints_[i].xy_m;
    if (d.norm() > 1e-9) {
      segment_yaw_rad_[i] = std::atan2(d.y(), d.x());
      moving.push_back(static_cast<int>(i));
    }
  }
  int last = moving.empty() ? -1 : moving.front();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = waypoints_[i + 1].xy_m - waypoints_[i].xy_m;
    if (d.norm() > 1e-9) {
      last = static_cast<int>(i);
    } else if (last >= 0) {
      segment_yaw_rad_[i] = segment_yaw_rad_[static_cast<std::size_t>(last)];
    }
  }
}

int PlanarMotion::Segment(double t_s) const {
  const auto it = std::upper_bound(waypoints_.begin(), waypoints_.end(), t_s,
                                   [](double t, const dataset::Waypoint& w) { return t < w.t_s; });
  const int i = static_cast<int>(it - waypoints_.begin()) - 1;
  return std::clamp(i, 0, std::max(0, static_cast<int>(waypoints_.size()) - 2));
}

Eigen::Vector2d PlanarMotion::Linear(double t_s) const {
  if (waypoints_.size() == 1 || t_s <= waypoints_.front().t_s) return waypoints_.front().xy_m;
  if (t_s >= waypoints_.back().t_s) return waypoints_.back().xy_m;
  const auto i = static_cast<std::size_t>(Segment(t_s));
  const auto& a = waypoints_[i];
  const auto& b = waypoints_[i + 1];
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  return (1.0 - u) * a.xy_m + u * b.xy_m;
}

double PlanarMotion::Tau_s(int i) const {
  const auto k = static_cast<std::size_t>(i);
  if (i <= 0 || k + 1 >= waypoints_.size()) return 0.0;
  return std::min({corner_s_, 0.5 * (waypoints_[k].t_s - waypoints_[k - 1].t_s),
                   0.5 * (waypoints_[k + 1].t_s - waypoints_[k].t_s)});
}

Eigen::Vector2d PlanarMotion::Position(double t_s) const {
  // nearest interior waypoint whose rounding window contains t
  const int i = Segment(t_s);
  for (int k : {i, i + 1}) {
    const double tau = Tau_s(k);
    if (tau <= 0.0) continue;
    const double tk = waypoints_[static_cast<std::size_t>(k)].t_s;
    if (std::abs(t_s - tk) < tau) {
      const Eigen::Vector2d a = Linear(tk - tau), b = waypoints_[static_cast<std::size_t>(k)].xy_m,
                            c = Linear(tk + tau);
      const double s = (t_s - (tk - tau)) / (2.0 * tau);
      return (1.0 - s) * (1.0 - s) * a + 2.0 * s * (1.0 - s) * b + s * s * c;
    }
  }
  return Linear(t_s);
}

Eigen::Vector2d PlanarMotion::Velocity(double t_s) const {
  constexpr double h = 1e-4;
  return (Position(t_s + h) - Position(t_s - h)) / (2.0 * h);
}

double PlanarMotion::Yaw_rad(double t_s) const {
  if (!follow_heading_) {
    if (waypoints_.size() == 1 || t_s <= waypoints_.front().t_s) {
      return *waypoints_.front().yaw_deg * kDegToRad;
    }
    if (t_s >= waypoints_.back().t_s) return *waypoints_.back().yaw_deg * kDegToRad;
    const auto i = static_cast<std::size_t>(Segment(t_s));
    const double ya = *waypoints_[i].yaw_deg * kDegToRad,
                 yb = *waypoints_[i + 1].yaw_deg * kDegToRad;
    const double u = (t_s - waypoints_[i].t_s) / (waypoints_[i + 1].t_s - waypoints_[i].t_s);
    return ya + u * (yb - ya);
  }
  const Eigen::Vector2d v = Velocity(t_s);
  if (v.norm() > kMinSpeed_mps) return std::atan2(v.y(), v.x());
  return segment_yaw_rad_[static_cast<std::size_t>(Segment(t_s))];
}

std::vector<dataset::Waypoint> TimedWaypoints(const dataset::MotionSpec& motion, double until_s) {
  using dataset::MotionKind;
  if (motion.kind != MotionKind::kPath) return motion.waypoints;
  std::vector<dataset::Waypoint> timed;
  double t = motion.start_s;
  const auto& points = motion.waypoints;
  std::size_t k = 0;
  timed.push_back({.t_s = t, .xy_m = points[0].xy_m});
  // walk the polyline at constant speed; a loop closes back to the first point and repeats
  while (t <= until_s) {
    std::size_t next = k + 1;
    if (next == points.size()) {
      if (!motion.loop) break;
      next = 0;
    }
    const double length_m = (points[next].xy_m - points[k].xy_m).norm();
    if (length_m > 1e-9) {
      t += length_m / motion.speed_mps;
      timed.push_back({.t_s = t, .xy_m = points[next].xy_m});
    }
    k = next;
  }
  return timed;
}

}  // namespace doaslam::sim
