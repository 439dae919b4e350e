// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/body_overlap.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "doaslam/error.hpp"

namespace doaslam::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(OverlapDepth, RectanglesByTheirSeparatingAxis) {
  const Footprint a{.half_size_m = {1.0, 0.5}};
  // side by side along x: 2.5 - 1 - 1 = 0.5 m apart, then 0.25 m into each other
  EXPECT_NEAR(OverlapDepth_m(a, {.centre_m = {2.5, 0.0}, .half_size_m = {1.0, 0.5}}), -0.5, 1e-12);
  EXPECT_NEAR(OverlapDepth_m(a, {.centre_m = {1.75, 0.0}, .half_size_m = {1.0, 0.5}}), 0.25,
              1e-12);
  // a unit square turned by 45 degrees reaches sqrt(2)/2 towards a's side x = 1
  const Footprint diamond{.centre_m = {1.5, 0.0}, .half_size_m = {0.5, 0.5}, .yaw_rad = kPi / 4};
  EXPECT_NEAR(OverlapDepth_m(a, diamond), std::sqrt(0.5) - 0.5, 1e-12);
  // the diamond's corner passes beside a's corner: separated along the diamond's own axis
  const Footprint beside{.centre_m = {1.6, 1.1}, .half_size_m = {0.5, 0.5}, .yaw_rad = kPi / 4};
  EXPECT_LT(OverlapDepth_m(a, beside), 0.0);
  EXPECT_DOUBLE_EQ(OverlapDepth_m(a, beside), OverlapDepth_m(beside, a));
}

TEST(OverlapDepth, DiscsAgainstDiscsAndRectangles) {
  const Footprint disc{.centre_m = {0.0, 2.0}, .half_size_m = {0.5, 0.5}, .disc = true};
  EXPECT_NEAR(OverlapDepth_m(disc, {.centre_m = {0.0, 0.0}, .half_size_m = {1.0, 1.0},
                                    .disc = true}),
              -0.5, 1e-12);
  const Footprint box{.half_size_m = {1.0, 1.0}};
  EXPECT_NEAR(OverlapDepth_m(disc, box), -0.5, 1e-12);  // 1 m from the side y = 1
  // towards a corner the gap is the distance to the corner, not to the sides' lines
  const Footprint near_corner{.centre_m = {1.3, 1.4}, .half_size_m = {0.5, 0.5}, .disc = true};
  EXPECT_NEAR(OverlapDepth_m(box, near_corner), 0.5 - 0.5, 1e-12);
  // centre inside: the radius plus the way out through the nearest side
  const Footprint inside{.centre_m = {0.0, 0.8}, .half_size_m = {0.1, 0.1}, .disc = true};
  EXPECT_NEAR(OverlapDepth_m(inside, box), 0.3, 1e-12);
}

dataset::Scenario Parse(const std::string& yaml) {
  return dataset::ParseScenario(yaml, "test.yaml", ".");
}

std::string Error(const dataset::Scenario& s) {
  try {
    static_cast<void>(CheckBodiesApart(s, PlanScenarioMotion(s)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kRig = "rig: {motion: {static: {position_m: [3, 1], yaw_deg: 90}}}\n";

// Cylinders (discs of radius 0.2 m) at 0.4 m/s from x = 1 reach 2 cm into a side at x = 2.8 at
// t = 4.05 s (the check's 0.05 s steps), when their centre passes x = 2.62.
TEST(CheckBodiesApart, ARobotThroughTheRigOrClutterIsAnError) {
  const std::string robot =
      "robots:\n  - {name: a, model: cylinder,\n     motion: {path: {points: [[1, Y], [5, Y]], "
      "speed_mps: 0.4}}}\n";
  auto along = [&](const std::string& y) {
    std::string text = robot;
    for (std::size_t at; (at = text.find('Y')) != std::string::npos;) text.replace(at, 1, y);
    return text;
  };
  // the rig at (3, 1) turned by 90 degrees spans x = 2.8 .. 3.2
  EXPECT_EQ(Error(Parse(along("1") + kRig)),
            "test.yaml:3: robots[0].motion: at t = 4.05 s robot 'a' at (2.62, 1.00) reaches 2 cm "
            "into the rig at (3.00, 1.00): a robot cannot pass through the observer");
  const std::string box = "clutter:\n  - {kind: box, position_m: [3, 3], size_m: [0.4, 0.4, 1]}\n";
  EXPECT_EQ(Error(Parse(box + along("3") + kRig)),
            "test.yaml:5: robots[0].motion: at t = 4.05 s robot 'a' at (2.62, 3.00) reaches 2 cm "
            "into clutter[0] (box) at (3.00, 3.00): bodies cannot pass through clutter");
  // boxes by their turned corners: a box of 0.4 m turned by 45 degrees reaches 0.28 m towards
  // the path at y = 3.45, unturned 0.2 m (5 cm clear)
  EXPECT_EQ(Error(Parse(box + along("3.45") + kRig)), "");
  const std::string turned =
      "clutter:\n  - {kind: box, position_m: [3, 3], yaw_deg: 45, size_m: [0.4, 0.4, 1]}\n";
  EXPECT_NE(Error(Parse(turned + along("3.45") + kRig)).find("cm into clutter[0] (box)"),
            std::string::npos);
  // the rig parked against a box: rig y 0.75 .. 1.25, box y 1.0 .. 1.4, both x 2.8 .. 3.2
  EXPECT_EQ(Error(Parse("clutter:\n  - {kind: box, position_m: [3, 1.2], size_m: [0.4, 0.4, 1]}\n" +
                        std::string(kRig))),
            "test.yaml:3: rig.motion: at t = 0.00 s the rig at (3.00, 1.00) reaches 25 cm into "
            "clutter[0] (box) at (3.00, 1.20): bodies cannot pass through clutter");
}

TEST(CheckBodiesApart, RobotsCrossingEachOtherAreReported) {
  // head-on at 0.5 m/s each from 4 m apart: they meet at t = 4 s and overlap by more than 1 cm
  // while their centres are less than 0.39 m apart, i.e. over 3.61 .. 4.39 s
  const dataset::Scenario s = Parse(
      "duration_s: 10\nrobots:\n"
      "  - {name: a, model: cylinder, motion: {path: {points: [[1, 3], [5, 3]], speed_mps: 0.5}}}\n"
      "  - {name: b, model: cylinder, motion: {path: {points: [[5, 3], [1, 3]], speed_mps: 0.5}}}"
      "\n" +
      std::string(kRig));
  const std::vector<std::string> crossings = CheckBodiesApart(s, PlanScenarioMotion(s));
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_EQ(crossings[0],
            "test.yaml:3: robots[0].motion: robot 'a' and robot 'b' pass through each other at "
            "t = 3.65–4.35 s, up to 40 cm deep (robots are kinematic bodies)");
}

TEST(CheckBodiesApart, ARandomWalkWithNoFreeStepIsAnError) {
  // in a 6 x 5 m room no point keeps 2.5 m + the footprint's 0.28 m from the walls
  const dataset::Scenario s = Parse(
      "robots:\n  - {name: w, model: cylinder,\n"
      "     motion: {random_walk: {start_m: [3, 2.5], clearance_m: 2.5}}}\n" + std::string(kRig));
  EXPECT_EQ(Error(s),
            "test.yaml:3: robots[0].motion: robot 'w' never leaves its start (3.00, 2.50): no "
            "step keeps clearance_m = 2.50 m around its footprint from the walls, the clutter and "
            "the other bodies");
}

// Random walkers hemmed in by the other robots of the built-in suite: sp3's spark4 at its own seed
// and at seed 102, and sp5's spark1 at seed 102, wait for a free step much of the time; no other
// walker of the suite waits more than a quarter of it at seeds own, 101 and 102.
TEST(CheckBodiesApart, RandomWalksThatMostlyWaitAreAWarning) {
  std::vector<std::string> waits;
  for (const auto& name : dataset::BuiltinScenarioNames()) {
    dataset::Scenario s = dataset::BuiltinScenario(name);
    for (std::uint64_t seed : {s.seed, std::uint64_t{101}, std::uint64_t{102}}) {
      s.seed = seed;
      for (const std::string& w : CheckBodiesApart(s, PlanScenarioMotion(s))) {
        if (w.find(" waits ") != std::string::npos) {
          waits.push_back(std::to_string(seed) + " " + w);
        }
      }
    }
  }
  const std::string tail =
      " % of the time: few steps keep clearance_m = 0.30 m around its footprint from the walls, "
      "the clutter and the other bodies";
  EXPECT_EQ(waits, (std::vector<std::string>{
                       "3 builtin:sp3:27: robots[3].motion: robot 'spark4' waits 35" + tail,
                       "102 builtin:sp3:27: robots[3].motion: robot 'spark4' waits 34" + tail,
                       "102 builtin:sp5:21: robots[0].motion: robot 'spark1' waits 66" + tail}));
}

TEST(CheckBodiesApart, EveryBuiltinScenarioAtTheSuitesSeeds) {
  for (const auto& name : dataset::BuiltinScenarioNames()) {
    dataset::Scenario s = dataset::BuiltinScenario(name);
    EXPECT_EQ(Error(s), "") << name;
    for (std::uint64_t seed : {101, 102}) {
      s.seed = seed;
      EXPECT_EQ(Error(s), "") << name << " at seed " << seed;
    }
  }
}

}  // namespace
}  // namespace doaslam::sim
