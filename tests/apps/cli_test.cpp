// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The doaslam program as a user runs it: exit codes, messages and the info summary.
#include <string>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
using doaslam::testing::kTumSlice;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

TEST(Cli, VersionAndHelpOnEveryLevel) {
  const CliRun version = Doaslam("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(Contains(version.output, "doaslam 0.")) << version.output;
  const CliRun help = Doaslam("--help");
  EXPECT_EQ(help.exit_code, 0);
  // every subcommand is listed, and answers --help with its own usage
  for (const std::string command : {"info", "leaderboard", "doa", "eval", "rir", "run", "simulate", "bench"}) {
    EXPECT_TRUE(Contains(help.output, "\n  " + command + " ")) << command << "\n" << help.output;
    const CliRun sub = Doaslam(command + " --help");
    EXPECT_EQ(sub.exit_code, 0) << command;
    EXPECT_TRUE(Contains(sub.output, "Usage: doaslam " + command)) << sub.output;
  }
  EXPECT_TRUE(Contains(Doaslam("info --help").output, "--calibration"));
  EXPECT_TRUE(Contains(Doaslam("eval ate --help").output, "--align"));
}

TEST(Cli, BadUsageExitsWith2) {
  const auto expect_bad = [](const std::string& args, const std::string& message) {
    const CliRun run = Doaslam(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_TRUE(Contains(run.output, message)) << args << "\n" << run.output;
  };
  expect_bad("", "A subcommand is required");
  expect_bad("no-such-command", "A subcommand is required");
  expect_bad("info", "SEQ is required");
  expect_bad("info " + kTumSlice.string() + " --max-diff -1", "--max-diff: must be > 0, got -1");
  expect_bad("info " + kTumSlice.string() + " --max-diff x", "--max-diff: expected a number, got 'x'");
}

TEST(Cli, InfoSummarisesTheTumSlice) {
  const CliRun run = Doaslam("info " + kTumSlice.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "TUM freiburg1 intrinsics")) << run.output;
  EXPECT_TRUE(Contains(run.output, "rgb frames    120 over 3.968 s")) << run.output;
  EXPECT_TRUE(Contains(run.output, "depth frames  121")) << run.output;
  EXPECT_TRUE(Contains(run.output, "camera poses: 497")) << run.output;
  EXPECT_TRUE(Contains(run.output, "audio         none")) << run.output;
}

TEST(Cli, InfoSummarisesAFullSequence) {
  doaslam::testing::TempDir tmp;
  doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(6, 2), tmp.Path() / "seq");
  const CliRun run = Doaslam("info " + (tmp.Path() / "seq").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "simulated, name 'synthetic'")) << run.output;
  EXPECT_TRUE(Contains(run.output, "associated    6 rgb/depth pairs")) << run.output;
  EXPECT_TRUE(Contains(run.output, "audio         7 channels at 16000 Hz, 0.200 s")) << run.output;
  EXPECT_TRUE(Contains(run.output, "array         azure-kinect, 7 microphones")) << run.output;
  EXPECT_TRUE(Contains(run.output, "masks: 6")) << run.output;
  EXPECT_TRUE(Contains(run.output, "id 1  spark-t")) << run.output;
  EXPECT_TRUE(Contains(run.output, "sounding")) << run.output;
}

TEST(Cli, InfoOnBadInputExitsWith2AndNamesTheProblem) {
  doaslam::testing::TempDir tmp;
  const CliRun missing = Doaslam("info " + (tmp.Path() / "none").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Contains(missing.output, "does not exist")) << missing.output;

  doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(2, 2), tmp.Path() / "seq");
  tmp.Write("seq/groundtruth.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 1\n");
  const CliRun bad = Doaslam("info " + (tmp.Path() / "seq").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.output, "groundtruth.txt:2: expected 8 numbers, got 7")) << bad.output;
}

TEST(Cli, EvalAteAndRpeOnTheTumGroundTruth) {
  const std::string gt = (kTumSlice / "groundtruth.txt").string();
  const CliRun ate = Doaslam("eval ate " + gt + " " + gt);
  ASSERT_EQ(ate.exit_code, 0) << ate.output;
  EXPECT_TRUE(Contains(ate.output, "ate.rmse 0.000000 m")) << ate.output;
  EXPECT_TRUE(Contains(ate.output, "ate.pairs 497")) << ate.output;
  const CliRun json = Doaslam("eval ate " + gt + " " + gt + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  for (const char* key : {"\"rmse\"", "\"mean\"", "\"median\"", "\"std\"", "\"min\"", "\"max\"", "\"pairs\": 497"}) {
    EXPECT_TRUE(Contains(json.output, key)) << key << " in " << json.output;
  }
  const CliRun rpe = Doaslam("eval rpe " + gt + " " + gt + " --delta 1 --delta-unit s");
  ASSERT_EQ(rpe.exit_code, 0) << rpe.output;
  EXPECT_TRUE(Contains(rpe.output, "rpe.trans.rmse 0.000000 m")) << rpe.output;
  EXPECT_TRUE(Contains(rpe.output, "rpe.rot.rmse 0.000000 deg")) << rpe.output;
}

TEST(Cli, EvalRejectsBadInputWithExit2) {
  doaslam::testing::TempDir tmp;
  const auto gt = tmp.Write("gt.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n3 2 0 1 0 0 0 1\n");
  const auto bad = tmp.Write("est.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 1\n");
  const CliRun parse = Doaslam("eval ate " + gt.string() + " " + bad.string());
  EXPECT_EQ(parse.exit_code, 2);
  EXPECT_TRUE(Contains(parse.output, "est.txt:2: expected 8 numbers, got 7")) << parse.output;
  const auto late = tmp.Write("late.txt", "11 0 0 0 0 0 0 1\n12 1 0 0 0 0 0 1\n13 2 0 1 0 0 0 1\n");
  const CliRun no_overlap = Doaslam("eval ate " + gt.string() + " " + late.string());
  EXPECT_EQ(no_overlap.exit_code, 2);
  EXPECT_TRUE(Contains(no_overlap.output, "only 0 pose pair(s) match")) << no_overlap.output;
  EXPECT_FALSE(Contains(no_overlap.output, "nan")) << no_overlap.output;
  const CliRun align = Doaslam("eval ate " + gt.string() + " " + gt.string() + " --align affine");
  EXPECT_EQ(align.exit_code, 2);
  EXPECT_TRUE(Contains(align.output, "--align: affine not in {se3,sim3,none}")) << align.output;
}

TEST(Cli, EvalDoaReportsBothGatesAndRejectsBadFiles) {
  doaslam::testing::TempDir tmp;
  const auto gt = tmp.Write("doa_groundtruth.txt", "0.008 1 179 0 2\n0.016 1 179 0 2\n");
  const auto est = tmp.Write("doa.txt", "0.008 -179 0.9\n0.016 89 0.5\n0.024 10 0.4\n");
  const CliRun run = Doaslam("eval doa " + tmp.Path().string() + " " + est.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "doa.gate30.mae 2.000 deg")) << run.output;
  EXPECT_TRUE(Contains(run.output, "doa.gate15.miss_rate 0.5000")) << run.output;
  EXPECT_TRUE(Contains(run.output, "doa.ospa1 20.667 deg")) << run.output;
  const auto empty = tmp.Write("none.txt", "# nothing detected\n");
  const CliRun none = Doaslam("eval doa " + gt.string() + " " + empty.string());
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_TRUE(Contains(none.output, "doa.gate30.mae n/a deg")) << none.output;
  EXPECT_TRUE(Contains(none.output, "doa.gate30.miss_rate 1.0000")) << none.output;
  EXPECT_FALSE(Contains(none.output, "nan")) << none.output;
  const auto bad = tmp.Write("bad.txt", "0.008 190 0.9\n");
  const CliRun rejected = Doaslam("eval doa " + gt.string() + " " + bad.string());
  EXPECT_EQ(rejected.exit_code, 2);
  EXPECT_TRUE(Contains(rejected.output, "bad.txt:1: azimuth_deg 190 is outside (-180, 180]"))
      << rejected.output;
}

}  // namespace
