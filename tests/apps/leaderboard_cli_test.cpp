// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// simulate -> leaderboard end to end on a small scenario, and the leaderboard's cache.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
using doaslam::testing::kTumSlice;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

std::string Read(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(LeaderboardCli, SimulatedSequenceAllTablesReportAndCache) {
  doaslam::testing::TempDir tmp;
  const auto seq = tmp.Path() / "mo1";
  const CliRun sim = Doaslam("simulate mo1 --duration 3 --width 320 --height 240 -o " + seq.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto report = tmp.Path() / "report";
  const std::string cmd = "leaderboard " + seq.string() + " --methods vo,doaslam,vo+oracle -o " + report.string();
  const CliRun first = Doaslam(cmd);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("| sequence | vo | doaslam | vo+oracle |"), std::string::npos) << first.output;
  EXPECT_EQ(first.output.find("failed"), std::string::npos) << first.output;
  EXPECT_EQ(first.output.find("nan"), std::string::npos) << first.output;

  const std::string csv = Read(report / "leaderboard.csv");
  // sequence folder, then the scenario its sequence.yaml says it was simulated from
  EXPECT_NE(csv.find("\nmo1,mo1,vo,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nmo1,mo1,doaslam,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nmo1,mo1,vo+oracle,ok,"), std::string::npos) << csv;
  const auto ratios = first.output.find("### ATE against vo");
  ASSERT_NE(ratios, std::string::npos) << first.output;
  EXPECT_LT(first.output.find("\n| doaslam | ", ratios), first.output.find("### Speed")) << first.output;
  EXPECT_EQ(first.output.find("over seeds"), std::string::npos) << "one seed: " << first.output;
  const std::string html = Read(report / "report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("DOA weights (dprtf)"), std::string::npos);

  // a second run reuses every cached run: the run folders are not rewritten
  const auto info = report / "runs" / "mo1" / "doaslam" / "info.json";
  const auto stamp = std::filesystem::last_write_time(info);
  const CliRun second = Doaslam(cmd);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(std::filesystem::last_write_time(info), stamp);
  EXPECT_EQ(Read(report / "leaderboard.csv").substr(0, 200), csv.substr(0, 200));
  EXPECT_NE(Read(report / "report.html").find("DOA weights (dprtf)"), std::string::npos) << "from the cached map";

  // the same scenario at another seed: a row of its own, and the median over both seeds
  const auto other = tmp.Path() / "mo1-seed7";
  ASSERT_EQ(Doaslam("simulate mo1 --seed 7 --duration 3 --width 320 --height 240 -o " + other.string()).exit_code, 0);
  const CliRun seeds = Doaslam("leaderboard " + seq.string() + " " + other.string() +
                               " --methods vo,doaslam,vo+oracle -o " + report.string());
  ASSERT_EQ(seeds.exit_code, 0) << seeds.output;
  EXPECT_NE(Read(report / "leaderboard.csv").find("\nmo1-seed7,mo1,doaslam,ok,"), std::string::npos);
  EXPECT_NE(seeds.output.find("| scenario (sequences) | vo | doaslam | vo+oracle |\n|---|---:|---:|---:|\n| mo1 (2) |"),
            std::string::npos)
      << seeds.output;
}

TEST(LeaderboardCli, BadInputExitsWith2) {
  doaslam::testing::TempDir tmp;
  EXPECT_EQ(Doaslam("leaderboard " + tmp.Path().string() + " -o " + (tmp.Path() / "r").string()).exit_code, 2);
  const CliRun bad = Doaslam("leaderboard " + kTumSlice.string() + " --methods vo,orbslam -o " +
                             (tmp.Path() / "r").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("unknown method 'orbslam'"), std::string::npos) << bad.output;
}

}  // namespace
