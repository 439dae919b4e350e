// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Bodies that pass through each other: the footprints of robots, the rig and the clutter standing
// on the floor, compared over a scenario's planned motion (SCENARIOS.md, motion).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/sim/scenario_motion.hpp"

namespace doaslam::sim {

/// A body's outline on the floor: a rectangle of half sides half_size_m turned by yaw_rad about
/// its centre, or a disc of radius half_size_m.x().
struct Footprint {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  bool disc = false;
};

/// How far the footprints reach into each other: the shortest translation that separates them
/// (> 0), or minus the gap between them (<= 0). Rectangles by the separating-axis theorem
/// [Gottschalk 1996]; a disc against a rectangle by the rectangle's nearest point to its centre.
double OverlapDepth_m(const Footprint& a, const Footprint& b);

/// Overlaps up to this depth are tolerated (a rounded corner may graze a body).
inline constexpr double kMaxOverlap_m = 0.01;

/// Compares the footprints every 0.05 s over [0, duration_s]. Throws InputError "<file>:<line>:
/// <motion key>: at t = … s <body> at (x, y) reaches … cm into <body> at (x, y): …" for the first
/// instant at which a robot reaches more than kMaxOverlap_m into the rig, or a robot or the rig
/// into a box, shelf or pillar; and for a random walk that never finds a free step (its start
/// leaves less than clearance_m around it). Returns the warnings, one line each: a pair of robots
/// crossing each other (robots are kinematic, and the built-in sp1, sp3–sp5 have such pairs), and a
/// random walk that waits more than a quarter of the time, hemmed in by its clearance.
std::vector<std::string> CheckBodiesApart(const dataset::Scenario& scenario,
                                          const ScenarioMotion& motion);

}  // namespace doaslam::sim
