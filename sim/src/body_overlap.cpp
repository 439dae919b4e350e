// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/body_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

constexpr double kStep_s = 0.05;
constexpr double kMaxWaitingShare = 0.25;  // of a random walk's time, before it is reported

std::string Fixed(double x, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

std::string Point(const Eigen::Vector2d& p) {
  return "(" + Fixed(p.x(), 2) + ", " + Fixed(p.y(), 2) + ")";
}

Eigen::Matrix2d Rotation(double yaw_rad) { return Eigen::Rotation2Dd(yaw_rad).toRotationMatrix(); }

// a rectangle's half extent along the unit vector `axis`
double Reach_m(const Footprint& r, const Eigen::Vector2d& axis) {
  const Eigen::Matrix2d R = Rotation(r.yaw_rad);
  return r.half_size_m.x() * std::abs(axis.dot(R.col(0))) +
         r.half_size_m.y() * std::abs(axis.dot(R.col(1)));
}

double RectangleRectangle_m(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d d = b.centre_m - a.centre_m;
  double depth_m = std::numeric_limits<double>::infinity();
  for (const Footprint* f : {&a, &b}) {
    const Eigen::Matrix2d R = Rotation(f->yaw_rad);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d axis = R.col(k);
      depth_m = std::min(depth_m, Reach_m(a, axis) + Reach_m(b, axis) - std::abs(d.dot(axis)));
    }
  }
  return depth_m;
}

double DiscRectangle_m(const Footprint& disc, const Footprint& r) {
  // the disc's centre in the rectangle's frame
  const Eigen::Vector2d c = Rotation(r.yaw_rad).transpose() * (disc.centre_m - r.centre_m);
  const Eigen::Vector2d outside = (c.cwiseAbs() - r.half_size_m).cwiseMax(0.0);
  const double radius_m = disc.half_size_m.x();
  if (outside.squaredNorm() > 0.0) return radius_m - outside.norm();
  return radius_m + (r.half_size_m - c.cwiseAbs()).minCoeff();
}

struct Body {
  std::string name;                 // "robot 'spark1'", "the rig", "clutter[2] (box)"
  const dataset::MotionSpec* spec;  // of a moving body (its `where` names it); nullptr: clutter
  const PlanarMotion* motion;       // the planned motion of a moving body
  Footprint footprint;              // at t = 0; moving bodies are re-placed at every sample
};

Footprint Rectangle(const Eigen::Vector3d& size_m) {
  return {.half_size_m = 0.5 * size_m.head<2>()};
}

}  // namespace

double OverlapDepth_m(const Footprint& a, const Footprint& b) {
  if (a.disc && b.disc) {
    return a.half_size_m.x() + b.half_size_m.x() - (a.centre_m - b.centre_m).norm();
  }
  if (a.disc) return DiscRectangle_m(a, b);
  if (b.disc) return DiscRectangle_m(b, a);
  return RectangleRectangle_m(a, b);
}

std::vector<std::string> CheckBodiesApart(const dataset::Scenario& s,
                                          const ScenarioMotion& motion) {
  std::vector<Body> moving;
  moving.push_back({"the rig", &s.rig.motion, &motion.rig, Rectangle(s.rig.size_m)});
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const dataset::RobotSpec& r = s.robots[i];
    Footprint f = Rectangle(r.size_m);
    if (r.model == dataset::RobotModel::kCylinder) {
      f = {.half_size_m = Eigen::Vector2d::Constant(0.5 * r.size_m.head<2>().minCoeff()),
           .disc = true};
    }
    moving.push_back({"robot '" + r.name + "'", &r.motion, &motion.robots[i], f});
  }
  std::vector<Body> fixed;
  for (std::size_t i = 0; i < s.clutter.size(); ++i) {
    const dataset::ClutterSpec& c = s.clutter[i];
    if (c.kind == dataset::ClutterKind::kPoster) continue;
    Footprint f = Rectangle(c.size_m);
    f.centre_m = c.position_m;
    if (c.kind == dataset::ClutterKind::kPillar) {
      f.disc = true;
    } else {
      f.yaw_rad = c.yaw_deg * std::numbers::pi / 180.0;
    }
    fixed.push_back(
        {"clutter[" + std::to_string(i) + "] (" + ToString(c.kind) + ")", nullptr, nullptr, f});
  }
  auto at = [](const Body& body) { return body.name + " at " + Point(body.footprint.centre_m); };
  auto overlap = [&](const Body& a, const Body& b, double t_s, double depth_m) {
    return a.spec->where + "at t = " + Fixed(t_s, 2) + " s " + at(a) + " reaches " +
           Fixed(100.0 * depth_m, 0) + " cm into " + at(b);
  };
  // robots crossing each other, per pair: the first episode and the deepest overlap of all
  struct Crossing {
    int episodes = 0;
    double start_s = 0.0, end_s = 0.0, depth_m = 0.0;
    bool ongoing = false;
  };
  std::vector<Crossing> crossing(moving.size() * moving.size());
  const auto n = static_cast<long long>(std::floor(s.duration_s / kStep_s + 1e-9));
  for (long long k = 0; k <= n; ++k) {
    const double t_s = static_cast<double>(k) * kStep_s;
    for (Body& b : moving) {
      b.footprint.centre_m = b.motion->Position(t_s);
      b.footprint.yaw_rad = b.motion->Yaw_rad(t_s);
    }
    for (std::size_t i = 0; i < moving.size(); ++i) {
      for (std::size_t j = i + 1; j < moving.size(); ++j) {
        const double depth_m = OverlapDepth_m(moving[i].footprint, moving[j].footprint);
        Crossing& c = crossing[i * moving.size() + j];
        if (depth_m <= kMaxOverlap_m) {
          c.ongoing = false;
          continue;
        }
        if (i == 0) {
          throw InputError(overlap(moving[j], moving[i], t_s, depth_m) +
                           ": a robot cannot pass through the observer");
        }
        if (!c.ongoing && ++c.episodes == 1) c.start_s = t_s;
        if (c.episodes == 1) c.end_s = t_s;
        c.ongoing = true;
        c.depth_m = std::max(c.depth_m, depth_m);
      }
      for (const Body& c : fixed) {
        const double depth_m = OverlapDepth_m(moving[i].footprint, c.footprint);
        if (depth_m > kMaxOverlap_m) {
          throw InputError(overlap(moving[i], c, t_s, depth_m) +
                           ": bodies cannot pass through clutter");
        }
      }
    }
  }
  std::vector<std::string> warnings;
  for (std::size_t i = 1; i < moving.size(); ++i) {
    for (std::size_t j = i + 1; j < moving.size(); ++j) {
      const Crossing& c = crossing[i * moving.size() + j];
      if (c.episodes == 0) continue;
      warnings.push_back(moving[i].spec->where + moving[i].name + " and " + moving[j].name +
                          " pass through each other at t = " + Fixed(c.start_s, 2) +
                          (c.end_s > c.start_s ? "–" + Fixed(c.end_s, 2) : std::string()) + " s" +
                          (c.episodes > 1 ? " and " + std::to_string(c.episodes - 1) +
                                                " more time" + (c.episodes > 2 ? "s" : "")
                                          : std::string()) +
                          ", up to " + Fixed(100.0 * c.depth_m, 0) +
                          " cm deep (robots are kinematic bodies)");
    }
  }
  // a random walk with no free step waits at its start for the whole sequence (an error), one
  // hemmed in by walls, clutter or bodies waits much of it (a warning)
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const dataset::MotionSpec& spec = *moving[i].spec;
    if (spec.kind != dataset::MotionKind::kRandomWalk || n == 0) continue;
    const Eigen::Vector2d start_m = spec.waypoints.front().xy_m;
    bool moved = false;
    long long waiting = 0;
    Eigen::Vector2d last_m = start_m;
    for (long long k = 1; k <= n; ++k) {
      const Eigen::Vector2d p_m = moving[i].motion->Position(static_cast<double>(k) * kStep_s);
      moved = moved || (p_m - start_m).norm() > 1e-3;  // the rounding leaves ~1e-16 m of noise
      if ((p_m - last_m).norm() < 0.1 * spec.speed_mps * kStep_s) ++waiting;
      last_m = p_m;
    }
    const std::string room = " m around its footprint from the walls, the clutter and the other "
                             "bodies";
    if (!moved) {
      throw InputError(spec.where + moving[i].name + " never leaves its start " + Point(start_m) +
                       ": no step keeps clearance_m = " + Fixed(spec.clearance_m, 2) + room);
    }
    const double waiting_share = static_cast<double>(waiting) / static_cast<double>(n);
    if (waiting_share > kMaxWaitingShare) {
      warnings.push_back(spec.where + moving[i].name + " waits " +
                          Fixed(100.0 * waiting_share, 0) +
                          " % of the time: few steps keep clearance_m = " +
                          Fixed(spec.clearance_m, 2) + room);
    }
  }
  return warnings;
}

}  // namespace doaslam::sim
