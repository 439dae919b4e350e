// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/planar_motion.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using dataset::Waypoint;
using doaslam::testing::ExpectErrorContaining;

TEST(PlanarMotion, LinearBetweenCornersAndHeldOutside) {
  const PlanarMotion m(
      {{.t_s = 0, .xy_m = {0, 0}}, {.t_s = 2, .xy_m = {2, 0}}, {.t_s = 4, .xy_m = {2, 2}}}, 0.4);
  EXPECT_TRUE(m.Position(-1.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(m.Position(1.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(m.Position(3.0).isApprox(Eigen::Vector2d(2, 1)));
  EXPECT_TRUE(m.Position(9.0).isApprox(Eigen::Vector2d(2, 2)));
  EXPECT_NEAR(m.Yaw_rad(1.0), 0.0, 1e-9);
  EXPECT_NEAR(m.Yaw_rad(3.0), std::numbers::pi / 2, 1e-9);
  // standing still after the end keeps the last heading
  EXPECT_NEAR(m.Yaw_rad(9.0), std::numbers::pi / 2, 1e-9);
}

TEST(PlanarMotion, RoundedCornerIsSmoothAndInsideTheHull) {
  const PlanarMotion m(
      {{.t_s = 0, .xy_m = {0, 0}}, {.t_s = 2, .xy_m = {2, 0}}, {.t_s = 4, .xy_m = {2, 2}}}, 0.4);
  Eigen::Vector2d previous_velocity = m.Velocity(1.5);
  for (double t = 1.5; t <= 2.5; t += 0.01) {
    const Eigen::Vector2d p = m.Position(t), v = m.Velocity(t);
    // inside the triangle (0,0), (2,0), (2,2): 0 <= y <= x <= 2
    EXPECT_GE(p.y(), -1e-12);
    EXPECT_LE(p.y(), p.x() + 1e-12);
    EXPECT_LE(p.x(), 2.0 + 1e-12);
    // continuous velocity: no jumps between 10 ms samples
    EXPECT_LT((v - previous_velocity).norm(), 0.05);
    previous_velocity = v;
  }
}

TEST(PlanarMotion, ExplicitYawIsInterpolated) {
  const PlanarMotion m(
      {{.t_s = 0, .xy_m = {1, 1}, .yaw_deg = 0.0}, {.t_s = 10, .xy_m = {1, 1}, .yaw_deg = 90.0}},
      0.4);
  EXPECT_NEAR(m.Yaw_rad(5.0), std::numbers::pi / 4, 1e-12);
  EXPECT_TRUE(m.Velocity(5.0).isZero(1e-9));
}

TEST(PlanarMotion, PathRunsAtConstantSpeedAndLoops) {
  dataset::MotionSpec path{.kind = dataset::MotionKind::kPath,
                           .waypoints = {{.xy_m = {1, 1}}, {.xy_m = {3, 1}}},
                           .speed_mps = 0.5,
                           .start_s = 1.0,
                           .loop = true};
  const auto timed = TimedWaypoints(path, 12.0);
  ASSERT_GE(timed.size(), 3u);
  EXPECT_DOUBLE_EQ(timed[0].t_s, 1.0);
  EXPECT_DOUBLE_EQ(timed[1].t_s, 5.0);
  EXPECT_DOUBLE_EQ(timed[2].t_s, 9.0);
  EXPECT_TRUE(timed[2].xy_m.isApprox(Eigen::Vector2d(1, 1)));
  const PlanarMotion m(timed, 0.4);
  EXPECT_NEAR(m.Velocity(3.0).norm(), 0.5, 1e-6);
  path.loop = false;
  EXPECT_EQ(TimedWaypoints(path, 12.0).size(), 2u);
}

TEST(PlanarMotion, RejectsBadWaypoints) {
  ExpectErrorContaining<InputError>([] { PlanarMotion({}, 0.4); },
                                    {"PlanarMotion", "at least one waypoint is needed"});
  ExpectErrorContaining<InputError>([] { PlanarMotion({{.t_s = 1}, {.t_s = 1}}, 0.4); },
                                    {"PlanarMotion", "waypoint times must strictly increase"});
  ExpectErrorContaining<InputError>(
      [] { PlanarMotion({{.t_s = 0}, {.t_s = 1, .yaw_deg = 90.0}}, 0.4); },
      {"PlanarMotion: waypoint 1 has a yaw but waypoint 0 has none",
       "on every waypoint or on none"});
  ExpectErrorContaining<InputError>(
      [] { PlanarMotion({{.t_s = 0, .yaw_deg = 0.0}, {.t_s = 1}, {.t_s = 2}}, 0.4); },
      {"PlanarMotion: waypoint 1 has no yaw but waypoint 0 has one"});
}

}  // namespace
}  // namespace doaslam::sim
