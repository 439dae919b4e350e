// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The doaslam program as a user runs it: exit codes, messages and the info summary.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"

namespace {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

CliRun Doaslam(const std::string& args) {
  const std::string command = std::string(DOASLAM_BINARY) + " " + args + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Cli, VersionAndHelpOnEveryLevel) {
  const CliRun version = Doaslam("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(Contains(version.output, "doaslam 0.")) << version.output;
  const CliRun help = Doaslam("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(Contains(help.output, "info")) << help.output;
  const CliRun info_help = Doaslam("info --help");
  EXPECT_EQ(info_help.exit_code, 0);
  EXPECT_TRUE(Contains(info_help.output, "--calibration")) << info_help.output;
}

TEST(Cli, BadUsageExitsWith2) {
  EXPECT_EQ(Doaslam("").exit_code, 2);
  EXPECT_EQ(Doaslam("no-such-command").exit_code, 2);
  EXPECT_EQ(Doaslam("info").exit_code, 2);
  EXPECT_EQ(Doaslam("info ../shared/data/tum_fr1_xyz_120 --max-diff -1").exit_code, 2);
}

TEST(Cli, InfoSummarisesTheTumSlice) {
  const CliRun run = Doaslam("info ../shared/data/tum_fr1_xyz_120");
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

}  // namespace
