// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam simulate` as a user runs it: listing, overrides, exit codes, nothing written on errors.
#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

namespace fs = std::filesystem;
using doaslam::testing::TempDir;

constexpr const char* kScenario = R"(name: cli
duration_s: 5
robots:
  - {model: cylinder, motion: {path: {points: [[2, 3], [4, 3]], speed_mps: 0.5}}}
rig:
  motion: {static: {position_m: [3, 1], yaw_deg: 90}}
)";

TEST(SimulateCli, ListsTheBuiltins) {
  const CliRun run = Doaslam("simulate --list");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"sp1", "sp5", "mo1", "mo4", "static", "silent", "crowded"}) {
    EXPECT_TRUE(Contains(run.output, name)) << name;
  }
}

TEST(SimulateCli, WritesAValidSequenceWithOverrides) {
  TempDir dir;
  const fs::path file = dir.Write("cli.yaml", kScenario);
  const std::string out = (dir.Path() / "seq").string();
  const std::string args = "simulate " + file.string() + " -o " + out +
                           " --duration 0.3 --width 64 --height 48 --seed 4 --threads 2";
  const CliRun run = Doaslam(args);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CliRun info = Doaslam("info " + out);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(Contains(info.output, "64x48")) << info.output;
  EXPECT_TRUE(Contains(info.output, "seed 4")) << info.output;
  EXPECT_TRUE(Contains(info.output, "rgb frames    9")) << info.output;
  std::ifstream copy(fs::path(out) / "scenario.yaml");
  std::string first;
  std::getline(copy, first);
  EXPECT_EQ(first, "# doaslam simulate overrides: seed=4 duration_s=0.300000 width=64 height=48");
  // an existing folder needs --force
  const CliRun again = Doaslam(args + " --no-audio");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(Contains(again.output, "--force")) << again.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "audio.wav"));
  ASSERT_EQ(Doaslam(args + " --no-audio --force").exit_code, 0);
  EXPECT_FALSE(fs::exists(fs::path(out) / "audio.wav"));
}

// robots are kinematic: two that cross are rendered through each other, with a warning (from
// 0.4 m apart at 1 m/s against each other: 30 cm deep at t = 0.3 s)
TEST(SimulateCli, RobotsCrossingEachOtherAreAWarning) {
  TempDir dir;
  const fs::path file = dir.Write("cross.yaml", R"(duration_s: 0.3
robots:
  - {model: cylinder, motion: {path: {points: [[2.8, 3], [4, 3]], speed_mps: 0.5}}}
  - {model: cylinder, motion: {path: {points: [[3.2, 3], [2, 3]], speed_mps: 0.5}}}
rig:
  motion: {static: {position_m: [3, 1], yaw_deg: 90}}
)");
  const std::string warning = "warning: " + file.string() + ":3: robots[0].motion: robot "
                              "'robot1' and robot 'robot2' pass through each other at t = "
                              "0.05–0.30 s, up to 30 cm deep (robots are kinematic bodies)";
  // --check says so and writes nothing
  const CliRun check = Doaslam("simulate " + file.string() + " --check --width 64 --height 48");
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(Contains(check.output, warning)) << check.output;
  EXPECT_TRUE(Contains(check.output, file.string() + ": scenario 'cross' is valid: 9 frames of "
                                     "64x48 at 30 Hz, 2 robots, audio at 16000 Hz; 1 warning"))
      << check.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.Path()), fs::directory_iterator()), 1);
  const CliRun run = Doaslam("simulate " + file.string() + " -o " + (dir.Path() / "seq").string() +
                             " --width 64 --height 48 --no-audio");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, warning)) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dir.Path() / "seq" / "rgb.txt"));
}

TEST(SimulateCli, BuiltinNameWinsOverAFolderOfThatName) {
  TempDir dir;
  fs::create_directory(dir.Path() / "static");
  const std::string command = "cd " + dir.Path().string() + " && " + DOASLAM_BINARY +
                              " simulate static -o seq --duration 0.1 --width 32 --height 24" +
                              " --no-audio 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(fs::is_regular_file(dir.Path() / "seq" / "rgb.txt"));
}

// Each error names what is wrong: the file, line and key of a misspelt key, the missing file, the
// unknown name, the overridden value (and that it came from the command line), and the option
// given alone. None of them leaves anything behind.
TEST(SimulateCli, BadInputExitsWith2AndWritesNothing) {
  TempDir dir;
  std::string text = kScenario;
  text.replace(text.find("speed_mps"), 9, "speed_mp");
  const fs::path file = dir.Write("bad.yaml", text);
  const fs::path out = dir.Path() / "seq";
  CliRun run = Doaslam("simulate " + file.string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(
      Contains(run.output, file.string() + ":4: unknown key 'speed_mp' in robots[0].motion.path"))
      << run.output;
  // a T60 shorter than the room's walls can absorb is found when the walls are set, and named
  // with the file and key
  const fs::path dry = dir.Write("dry.yaml", std::string(kScenario) + "room: {t60_s: 0.001}\n");
  run = Doaslam("simulate " + dry.string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, dry.string() + ": room.t60_s: t60_s = 0.001 is impossible for "
                                   "a (6, 5, 3) m room"))
      << run.output;
  // a robot driving through the observer, found before anything is rendered
  std::string through = kScenario;
  through.replace(through.find("[[2, 3], [4, 3]], speed_mps: 0.5"), 32,
                  "[[2, 1], [4, 1]], speed_mps: 0.4");
  // refused alike when writing a sequence and with --check
  const auto expect_refused_by_checks = [&](const fs::path& file, const std::string& message) {
    for (const std::string& output : {" -o " + out.string(), std::string(" --check")}) {
      const CliRun refused = Doaslam("simulate " + file.string() + output);
      EXPECT_EQ(refused.exit_code, 2) << output;
      EXPECT_TRUE(Contains(refused.output, file.string() + message)) << refused.output;
    }
  };
  const fs::path into = dir.Write("into.yaml", through);
  expect_refused_by_checks(into, ":4: robots[0].motion: at t = 1.55 s robot 'robot1' at (2.62, "
                                 "1.00) reaches 2 cm into the rig at (3.00, 1.00): a robot cannot "
                                 "pass through the observer");
  // more robots than the renderer has textures for: 3 for the room, 1 for the cylinder, 2 for
  // each spark-t
  std::string crowd = kScenario;
  for (int i = 0; i < 49; ++i) {
    crowd.replace(crowd.find("rig:"), 0,
                  "  - {model: spark-t, motion: {static: {position_m: [5, 4]}}}\n");
  }
  expect_refused_by_checks(dir.Write("crowded.yaml", crowd), ": the scene needs 102 textures");
  const fs::path missing = dir.Path() / "missing.yaml";
  run = Doaslam("simulate " + missing.string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "cannot open '" + missing.string() + "'")) << run.output;
  run = Doaslam("simulate sp9 -o " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "unknown built-in scenario 'sp9' (known: sp1,")) << run.output;
  run = Doaslam("simulate sp1 -o " + out.string() + " --duration -1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "scenario 'sp1': duration_s = -1 must lie in (0, 3600] s "
                                   "(after the command-line overrides duration_s=-1.000000)"))
      << run.output;
  run = Doaslam("simulate sp1 -o " + out.string() + " --seed 99999999999999999999");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--seed: expected a whole number from 0 to "
                                   "9223372036854775807, got 99999999999999999999"))
      << run.output;
  run = Doaslam("simulate sp1 -o " + out.string() + " --width 64");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "simulate: give --width and --height together")) << run.output;
  EXPECT_FALSE(fs::exists(out));
  // bad.yaml, dry.yaml, into.yaml and crowded.yaml, nothing else
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.Path()), fs::directory_iterator()), 4);
}

}  // namespace
