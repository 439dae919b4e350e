// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/scenario.hpp"

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::TempDir;

constexpr const char* kScenario = R"(name: tiny
duration_s: 2
seed: 7
room:
  size_m: [6, 5, 3]
  t60_s: 0.3
  floor: {rgb: [0.5, 0.4, 0.3], texture: checker, tile_m: 0.5}
clutter:
  - {kind: box, position_m: [1, 1], size_m: [0.4, 0.4, 0.8], yaw_deg: 30}
  - {kind: poster, wall: "y=Ly", position_m: [3, 1.5], size_m: [1, 0.6]}
robots:
  - name: a
    model: agv
    motion: {waypoints: [[0, 2, 2], [2, 3, 2]]}
  - {name: b, sound: silent, motion: {path: {points: [[1, 3], [4, 3]], speed_mps: 0.5, loop: true}}}
  - {name: c, model: box, motion: {random_walk: {start_m: [4, 4], seed: 3}}}
rig:
  camera_pitch_deg: 5
  motion: {static: {position_m: [3, 0.8], yaw_deg: 90}}
camera: {width: 160, height: 120, fx: 100, fy: 100, cx: 79.5, cy: 59.5, rate_hz: 10}
audio: {ambient_db_spl: 25, sensor_noise: false}
)";

// replaces the first occurrence of `from` in kScenario
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = kScenario;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

// Every value kScenario writes is read into its field; the robots' sound and the kind of each
// motion follow from the model and the motion key.
TEST(Scenario, ReadsEveryField) {
  TempDir dir;
  const Scenario s = ReadScenario(dir.Write("tiny.yaml", kScenario));
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.room.size_m, Eigen::Vector3d(6, 5, 3));
  EXPECT_EQ(s.room.t60_s, 0.3);
  EXPECT_FALSE(s.room.absorption.has_value());
  EXPECT_EQ(s.room.floor.rgb, Eigen::Vector3d(0.5, 0.4, 0.3));
  EXPECT_EQ(s.room.floor.texture, TextureKind::kChecker);
  EXPECT_EQ(s.room.floor.tile_m, 0.5);

  ASSERT_EQ(s.clutter.size(), 2u);
  const ClutterSpec& box = s.clutter[0];
  EXPECT_EQ(box.kind, ClutterKind::kBox);
  EXPECT_EQ(box.position_m, Eigen::Vector2d(1, 1));
  EXPECT_EQ(box.size_m, Eigen::Vector3d(0.4, 0.4, 0.8));
  EXPECT_EQ(box.yaw_deg, 30.0);
  EXPECT_EQ(box.wall, "");
  const ClutterSpec& poster = s.clutter[1];
  EXPECT_EQ(poster.kind, ClutterKind::kPoster);
  EXPECT_EQ(poster.wall, "y=Ly");
  EXPECT_EQ(poster.position_m, Eigen::Vector2d(3, 1.5));  // along the wall, height
  EXPECT_EQ(poster.size_m, Eigen::Vector3d(1, 0, 0.6));   // width, -, height

  ASSERT_EQ(s.robots.size(), 3u);
  const RobotSpec& a = s.robots[0];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.model, RobotModel::kAgv);
  EXPECT_EQ(a.sound, SoundProfile::kLargeWheeled);  // the agv's own
  EXPECT_EQ(a.motion.kind, MotionKind::kWaypoints);
  ASSERT_EQ(a.motion.waypoints.size(), 2u);
  EXPECT_EQ(a.motion.waypoints[0], (Waypoint{.t_s = 0, .xy_m = {2, 2}}));  // no yaw: unset
  EXPECT_EQ(a.motion.waypoints[1], (Waypoint{.t_s = 2, .xy_m = {3, 2}}));
  const RobotSpec& b = s.robots[1];
  EXPECT_EQ(b.name, "b");
  EXPECT_EQ(b.model, RobotModel::kSparkT);  // the default model
  EXPECT_EQ(b.sound, SoundProfile::kSilent);
  EXPECT_EQ(b.motion.kind, MotionKind::kPath);
  ASSERT_EQ(b.motion.waypoints.size(), 2u);
  EXPECT_EQ(b.motion.waypoints[0].xy_m, Eigen::Vector2d(1, 3));
  EXPECT_EQ(b.motion.waypoints[1].xy_m, Eigen::Vector2d(4, 3));
  EXPECT_EQ(b.motion.speed_mps, 0.5);
  EXPECT_TRUE(b.motion.loop);
  const RobotSpec& c = s.robots[2];
  EXPECT_EQ(c.name, "c");
  EXPECT_EQ(c.model, RobotModel::kBox);
  EXPECT_EQ(c.motion.kind, MotionKind::kRandomWalk);
  ASSERT_EQ(c.motion.waypoints.size(), 1u);
  EXPECT_EQ(c.motion.waypoints[0].xy_m, Eigen::Vector2d(4, 4));  // start_m
  EXPECT_EQ(c.motion.seed, 3u);

  EXPECT_EQ(s.rig.camera_pitch_deg, 5.0);
  EXPECT_EQ(s.rig.motion.kind, MotionKind::kStatic);
  ASSERT_EQ(s.rig.motion.waypoints.size(), 1u);
  EXPECT_EQ(s.rig.motion.waypoints[0].xy_m, Eigen::Vector2d(3, 0.8));
  EXPECT_EQ(s.rig.motion.waypoints[0].yaw_deg, 90.0);

  EXPECT_EQ(s.camera.width, 160);
  EXPECT_EQ(s.camera.height, 120);
  EXPECT_EQ(s.camera.rate_hz, 10.0);
  // fx = fy = 100 become the field of view, 2 atan(H / (2 fy)) (ALGORITHMS.md §7.8); cx and cy
  // are only checked, as the centre (W - 1) / 2 and (H - 1) / 2 that MuJoCo renders
  EXPECT_NEAR(s.camera.fovy_deg, 2.0 * std::atan(0.6) * 180.0 / 3.14159265358979, 1e-9);
  EXPECT_EQ(s.audio.ambient_db_spl, 25.0);
  EXPECT_FALSE(s.audio.sensor_noise);
  EXPECT_EQ(s.source_text, kScenario);
}

TEST(Scenario, DefaultsGive640x480At30Hz) {
  const Scenario s = ParseScenario("rig: {motion: {static: {position_m: [3, 2]}}}\n", "x.yaml", {});
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  EXPECT_EQ(s.camera.rate_hz, 30.0);
  EXPECT_EQ(s.audio.sample_rate_hz, 16000.0);
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("  t60_s: 0.3", "  t60: 0.3"), "bad.yaml", {}); },
      {"bad.yaml:6", "unknown key 't60'", "room"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("camera_pitch_deg", "camera_pitch"), "bad.yaml", {}); },
      {"bad.yaml:18", "camera_pitch"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("speed_mps: 0.5", "sped_mps: 0.5"), "bad.yaml", {}); },
      {"bad.yaml:15", "sped_mps"});
}

TEST(Scenario, BodiesOutsideTheRoomAreErrors) {
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("[2, 3, 2]]", "[2, 6.5, 2]]"), "bad.yaml", {}); },
      {"bad.yaml:14", "robots[0].motion", "point 1", "wall"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("[3, 0.8]", "[3, 0.1]"), "bad.yaml", {}); },
      {"bad.yaml:19", "rig.motion", "wall"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("position_m: [1, 1]", "position_m: [7, 1]"), "bad.yaml", {}); },
      {"bad.yaml:9", "clutter[0]", "wall"});
  ExpectErrorContaining<InputError>(
      [] {
        ParseScenario(Edited("[3, 1.5], size_m: [1, 0.6]", "[3, 2.9], size_m: [1, 0.6]"),
                      "bad.yaml", {});
      },
      {"bad.yaml:10", "poster"});
}

TEST(Scenario, TurnedShelfIsCheckedByItsCorners) {
  const std::string rig = "rig: {motion: {static: {position_m: [3, 2]}}}\n";
  const Scenario s = ParseScenario(
      "clutter:\n  - {kind: shelf, position_m: [0.25, 2], size_m: [0.4, 1.2, 1.6]}\n" + rig,
      "x.yaml", {});
  ASSERT_EQ(s.clutter.size(), 1u);
  EXPECT_EQ(s.clutter[0].kind, ClutterKind::kShelf);
  ExpectErrorContaining<InputError>(
      [&] {
        ParseScenario("clutter:\n  - {kind: shelf, position_m: [0.25, 2], size_m: [0.4, 1.2, "
                      "1.6], yaw_deg: 90}\n" + rig,
                      "x.yaml", {});
      },
      {"x.yaml:2", "clutter[0]", "shelf through a wall"});
}

TEST(Scenario, ImpossibleCameraIsAnError) {
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("fx: 100", "fx: 101"), "bad.yaml", {}); },
      {"bad.yaml:20", "camera.fx", "square pixels"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("cx: 79.5", "cx: 80"), "bad.yaml", {}); },
      {"bad.yaml:20", "camera.cx", "79.5"});
  ExpectErrorContaining<InputError>(
      [] { ParseScenario(Edited("width: 160", "width: 0"), "bad.yaml", {}); },
      {"bad.yaml:20", "camera.width"});
}

TEST(Scenario, MotionNeedsExactlyOneKind) {
  ExpectErrorContaining<InputError>(
      [] {
        ParseScenario(Edited("{static: {position_m: [3, 0.8], yaw_deg: 90}}",
                             "{static: {position_m: [3, 0.8]}, waypoints: [[0, 3, 1]]}"),
                      "bad.yaml", {});
      },
      {"bad.yaml:19", "exactly one"});
  ExpectErrorContaining<InputError>(
      [] {
        ParseScenario(Edited("[[0, 2, 2], [2, 3, 2]]", "[[0, 2, 2], [0, 3, 2]]"), "bad.yaml", {});
      },
      {"bad.yaml:14", "strictly increase"});
}

// What the simulator is not built for is refused at the key's line: a supersonic robot, a
// sequence of years, a depth scale 16-bit images cannot hold, a rig of no size, more robots than
// the renderer takes; and what yaml-cpp passes without a word: a key given twice, an empty file.
TEST(Scenario, ValuesBeyondTheSimulatorsRangeAreErrors) {
  const auto expect_bad = [](const std::string& from, const std::string& to,
                             std::vector<std::string> parts) {
    ExpectErrorContaining<InputError>([&] { ParseScenario(Edited(from, to), "bad.yaml", {}); },
                                      parts);
  };
  expect_bad("speed_mps: 0.5", "speed_mps: 1e6",
             {"bad.yaml:15", "robots[1].motion.path.speed_mps",
              "expected a positive number of at most 10 m/s"});
  expect_bad("[[0, 2, 2], [2, 3, 2]]", "[[0, 2, 2], [0.01, 3, 2]]",
             {"bad.yaml:14", "reaching this waypoint takes 100.000000 m/s; at most 10 m/s"});
  expect_bad("speed_mps: 0.5", "speed_mps: 0.5, start_s: -1e300",
             {"bad.yaml:15", "start_s: must lie within 3600 s of the start"});
  expect_bad("duration_s: 2", "duration_s: 1e8",
             {"bad.yaml:2", "duration_s: expected a positive number of at most 3600 s"});
  expect_bad("t60_s: 0.3", "t60_s: 1e6",
             {"bad.yaml:6", "room.t60_s: expected a positive number of at most 10 s"});
  expect_bad("rate_hz: 10", "rate_hz: 1e9",
             {"bad.yaml:20", "camera.rate_hz: at most 1000 Hz"});
  expect_bad("rate_hz: 10}", "rate_hz: 10, depth_scale: 20000}",
             {"bad.yaml:20", "camera.depth_scale: depth_scale 20000 must lie in [100, 7832]",
              "8.36 m diagonal"});
  expect_bad("  camera_pitch_deg: 5", "  camera_pitch_deg: 5\n  size_m: [0, 0.3, 0.3]",
             {"bad.yaml:19", "rig.size_m: every side must be > 0 m"});
  expect_bad("seed: 7", "seed: 7\nduration_s: 3",
             {"bad.yaml:4", "key 'duration_s' is given twice"});
  expect_bad("  t60_s: 0.3", "  t60_s: 0.3\n  size_m: [7, 5, 3]",
             {"bad.yaml:7", "key 'size_m' in room is given twice"});
  // at the key's line, not at the file's first
  expect_bad("audio: {ambient_db_spl: 25", "audio: {sample_rate_hz: 16000.5, ambient_db_spl: 25",
             {"bad.yaml:21", "audio.sample_rate_hz: 16000.5 must be a whole number of hertz in "
                             "[250, 384000]"});
  expect_bad("ambient_db_spl: 25", "ambient_db_spl: 120",
             {"bad.yaml:21", "audio.ambient_db_spl: 120 must be at most 100 dB SPL"});
  expect_bad("duration_s: 2", "duration_s: 0.05",
             {"bad.yaml:2", "duration_s: 0.05 s at 10 Hz gives no camera frame"});
  // texture periods: only the room's surfaces have one, within [0.01, 50] m
  expect_bad("tile_m: 0.5", "tile_m: 1e-6", {"bad.yaml:7", "room.floor.tile_m: 1e-6 must lie in "
                                                           "[0.01, 50] m"});
  expect_bad("model: agv", "model: agv\n    look: {tile_m: 0.3}",
             {"bad.yaml:14", "robots[0].look.tile_m: only the room's walls, floor and ceiling "
                             "repeat their texture"});
  // names name the sequence and the objects
  expect_bad("name: tiny", "name: \"\"", {"bad.yaml:1", "name: expected a name, got an empty one"});
  expect_bad("- name: a", "- name: ' '", {"bad.yaml:12", "robots[0].name: expected a name"});
  ExpectErrorContaining<InputError>([] { ParseScenario("# only a comment\n", "x.yaml", {}); },
                                    {"x.yaml: the file is empty"});
}

TEST(Scenario, EveryBuiltinParses) {
  for (const auto& name : BuiltinScenarioNames()) {
    SCOPED_TRACE(name);
    const Scenario s = BuiltinScenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.source_name, "builtin:" + name);
  }
  EXPECT_GE(BuiltinScenario("crowded").robots.size(), 8u);
  EXPECT_EQ(BuiltinScenario("sp1").robots.size(), 5u);
  EXPECT_TRUE(BuiltinScenario("static").robots.empty());
  for (const auto& r : BuiltinScenario("silent").robots) EXPECT_EQ(r.sound, SoundProfile::kSilent);
  ExpectErrorContaining<InputError>([] { BuiltinScenario("sp9"); }, {"sp9", "sp1", "crowded"});
}

}  // namespace
}  // namespace doaslam::dataset
