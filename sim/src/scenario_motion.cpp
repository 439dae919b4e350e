// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/scenario_motion.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>

namespace doaslam::sim {

namespace {

using dataset::MotionKind;

constexpr double kWalkStep_s = 0.1;
constexpr int kWalkRetries = 24;

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double FootprintRadius_m(const Eigen::Vector3d& size_m) {
  return 0.5 * std::hypot(size_m.x(), size_m.y());
}

struct Obstacle {
  const PlanarMotion* motion = nullptr;  // scripted body, or nullptr for a fixed disc
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

struct Walker {
  const dataset::MotionSpec* spec = nullptr;
  double radius_m = 0.0;
  std::mt19937_64 rng;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  std::vector<dataset::Waypoint> walk;
};

// seeded random walks (docs/SCENARIOS.md), stepped together so that every walker sees the others:
// heading diffusion, and a re-drawn heading whenever the next step would come closer than the
// clearance to a wall, an obstacle or another walker; after kWalkRetries tries the walker waits
void RandomWalks(std::vector<Walker>& walkers, const dataset::Scenario& s,
                 const std::vector<Obstacle>& obstacles) {
  const Eigen::Vector3d& room = s.room.size_m;
  auto free = [&](std::size_t w, const Eigen::Vector2d& p, double t) {
    const double gap = walkers[w].radius_m + walkers[w].spec->clearance_m;
    if (p.x() < gap || p.y() < gap || p.x() > room.x() - gap || p.y() > room.y() - gap) {
      return false;
    }
    for (const auto& o : obstacles) {
      const Eigen::Vector2d q = o.motion ? o.motion->Position(t) : o.xy_m;
      if ((p - q).norm() < gap + o.radius_m) return false;
    }
    for (std::size_t j = 0; j < walkers.size(); ++j) {
      if (j != w && (p - walkers[j].p).norm() < gap + walkers[j].radius_m) return false;
    }
    return true;
  };
  std::uniform_real_distribution<double> any(-std::numbers::pi, std::numbers::pi);
  const auto steps = static_cast<long long>(std::ceil(s.duration_s / kWalkStep_s)) + 1;
  for (long long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kWalkStep_s;
    for (std::size_t w = 0; w < walkers.size(); ++w) {
      Walker& walker = walkers[w];
      const dataset::MotionSpec& m = *walker.spec;
      std::normal_distribution<double> turn(
          0.0, m.turn_std_deg * std::numbers::pi / 180.0 * std::sqrt(kWalkStep_s));
      walker.heading_rad += turn(walker.rng);
      for (int attempt = 0; attempt <= kWalkRetries; ++attempt) {
        if (attempt > 0) walker.heading_rad += any(walker.rng) * std::min(1.0, attempt / 8.0);
        const Eigen::Vector2d q = walker.p + m.speed_mps * kWalkStep_s *
                                                 Eigen::Vector2d(std::cos(walker.heading_rad),
                                                                 std::sin(walker.heading_rad));
        if (free(w, q, t)) {
          walker.p = q;
          break;
        }
      }
      walker.walk.push_back({.t_s = t, .xy_m = walker.p});
    }
  }
}

Walker StartWalker(const dataset::MotionSpec& m, const Eigen::Vector3d& size_m,
                   std::uint64_t seed) {
  const dataset::Waypoint& start = m.waypoints.front();
  return {.spec = &m,
          .radius_m = FootprintRadius_m(size_m),
          .rng = std::mt19937_64(seed),
          .p = start.xy_m,
          .heading_rad = start.yaw_deg.value_or(0.0) * std::numbers::pi / 180.0,
          .walk = {{.t_s = 0.0, .xy_m = start.xy_m}}};
}

}  // namespace

Eigen::Isometry3d ScenarioMotion::WorldFromRobot(std::size_t index, double t_s) const {
  const Eigen::Vector2d xy = robots[index].Position(t_s);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(robots[index].Yaw_rad(t_s), Eigen::Vector3d::UnitZ()).matrix();
  pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.5 * robot_height_m[index]);
  return pose;
}

Eigen::Isometry3d ScenarioMotion::WorldFromRig(double t_s) const {
  const Eigen::Vector2d xy = rig.Position(t_s);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(rig.Yaw_rad(t_s), Eigen::Vector3d::UnitZ()).matrix();
  pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.5 * rig_height_m);
  return pose;
}

ScenarioMotion PlanScenarioMotion(const dataset::Scenario& s) {
  const double until_s = s.duration_s + 1.0;
  auto fixed = [&](const dataset::MotionSpec& m) {
    return PlanarMotion(TimedWaypoints(m, until_s), m.corner_s);
  };
  const dataset::RigSpec& r = s.rig;
  // camera at the front of the base; optical z along the rig's x, pitched down (x_cam = -y_rig)
  Eigen::Matrix3d rig_R_cam;
  rig_R_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d rig_from_cam = Eigen::Isometry3d::Identity();
  rig_from_cam.linear() =
      rig_R_cam *
      Eigen::AngleAxisd(-r.camera_pitch_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX())
          .matrix();
  rig_from_cam.translation() =
      Eigen::Vector3d(0.5 * r.size_m.x(), 0.0, r.camera_height_m - 0.5 * r.size_m.z());
  ScenarioMotion motion{.rig = r.motion.kind == MotionKind::kRandomWalk
                                   ? PlanarMotion(r.motion.waypoints, 0.0)
                                   : fixed(r.motion),
                        .rig_from_cam = rig_from_cam,
                        .cam_from_array = r.cam_from_array,
                        .rig_height_m = r.size_m.z()};
  // obstacles: clutter standing on the floor, then scripted bodies
  std::vector<Obstacle> obstacles;
  for (const auto& c : s.clutter) {
    if (c.kind == dataset::ClutterKind::kPoster) continue;
    obstacles.push_back({.xy_m = c.position_m,
                         .radius_m = c.kind == dataset::ClutterKind::kPillar
                                         ? 0.5 * c.size_m.x()
                                         : FootprintRadius_m(c.size_m)});
  }
  // scripted bodies are obstacles for the random walkers, which are planned together
  std::vector<std::optional<PlanarMotion>> planned(s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].motion.kind != MotionKind::kRandomWalk) planned[i] = fixed(s.robots[i].motion);
  }
  std::vector<Walker> walkers;
  std::vector<std::size_t> walker_robot;  // robot index per walker; SIZE_MAX = the rig
  if (r.motion.kind == MotionKind::kRandomWalk) {
    walkers.push_back(
        StartWalker(r.motion, r.size_m, SplitMix64(s.seed ^ SplitMix64(r.motion.seed + 0x5157))));
    walker_robot.push_back(SIZE_MAX);
  } else {
    obstacles.push_back({.motion = &motion.rig, .radius_m = FootprintRadius_m(r.size_m)});
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const auto& robot = s.robots[i];
    if (planned[i]) {
      obstacles.push_back({.motion = &*planned[i], .radius_m = FootprintRadius_m(robot.size_m)});
    } else {
      walkers.push_back(
          StartWalker(robot.motion, robot.size_m,
                      SplitMix64(s.seed ^ SplitMix64(robot.motion.seed * 1000003ULL + i))));
      walker_robot.push_back(i);
    }
  }
  RandomWalks(walkers, s, obstacles);
  for (std::size_t w = 0; w < walkers.size(); ++w) {
    PlanarMotion walked(std::move(walkers[w].walk), walkers[w].spec->corner_s);
    if (walker_robot[w] == SIZE_MAX) {
      motion.rig = std::move(walked);
    } else {
      planned[walker_robot[w]] = std::move(walked);
    }
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    motion.robots.push_back(*planned[i]);
    motion.robot_height_m.push_back(s.robots[i].size_m.z());
  }
  return motion;
}

}  // namespace doaslam::sim
