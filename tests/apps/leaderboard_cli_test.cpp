// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// simulate -> leaderboard end to end on a small scenario, and the leaderboard's cache.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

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
  // the tables say which build on which CPU made the runs (the DOA-fed methods depend on it)
  EXPECT_EQ(first.output.rfind("Runs made by doaslam ", 0), 0u) << first.output;
  if (DOASLAM_NATIVE_BUILD) {
    EXPECT_NE(first.output.find(" -march=native) on "), std::string::npos) << first.output;
  }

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
  EXPECT_NE(html.find("<p>Runs made by doaslam "), std::string::npos);

  // a second run reuses every cached run: no run folder is rewritten, and the scores (speed
  // included, read from the cache) are the same
  std::map<std::filesystem::path, std::filesystem::file_time_type> stamps;
  for (const char* method : {"vo", "doaslam", "vo+oracle"}) {
    const auto info = report / "runs" / "mo1" / method / "info.json";
    stamps[info] = std::filesystem::last_write_time(info);
  }
  const CliRun second = Doaslam(cmd);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  for (const auto& [info, stamp] : stamps) EXPECT_EQ(std::filesystem::last_write_time(info), stamp) << info;
  EXPECT_EQ(Read(report / "leaderboard.csv"), csv);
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

// A method a sequence cannot serve (doaslam on the TUM slice: no audio, no array) is a result of
// the leaderboard, not bad input: its cell says `failed` and the other methods are scored. vo's
// cell is its ATE RMSE, in bold as the best (the only) one, within the 1.5 cm that the odometry
// reaches on the slice (TumSliceVo.AteBelowOnePointFiveCentimetresAndNoLostFrame), and it is the
// ate_rmse_m of vo's row in leaderboard.csv, rounded to the table's four decimals.
TEST(LeaderboardCli, AMethodTheSequenceCannotServeIsAFailedRun) {
  doaslam::testing::TempDir tmp;
  const CliRun run = Doaslam("leaderboard " + kTumSlice.string() + " --methods vo,doaslam -o " +
                             (tmp.Path() / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // the sequence's row of the ATE table: | tum_fr1_xyz_120 | **vo's ATE** | doaslam's cell |
  const std::regex table_row(R"(\n\| tum_fr1_xyz_120 \| \*\*(\d+\.\d{4})\*\* \| (\S+) \|\n)");
  std::smatch cells;
  ASSERT_TRUE(std::regex_search(run.output, cells, table_row)) << run.output;
  const std::string vo_cell = cells[1].str();
  EXPECT_LE(std::stod(vo_cell), 0.015) << run.output;
  EXPECT_EQ(cells[2].str(), "failed") << run.output;

  // leaderboard.csv: sequence,scenario,method,status,ate_rmse_m,... (no scenario: not simulated)
  std::map<std::string, std::vector<std::string>> rows;  // by method
  std::istringstream csv(Read(tmp.Path() / "r" / "leaderboard.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  ASSERT_EQ(line.rfind("sequence,scenario,method,status,ate_rmse_m,", 0), 0u) << line;
  while (std::getline(csv, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ASSERT_GE(fields.size(), 5u) << line;
    EXPECT_EQ(fields[0], "tum_fr1_xyz_120") << line;
    rows[fields[2]] = fields;
  }
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_TRUE(rows.contains("vo") && rows.contains("doaslam"));
  EXPECT_EQ(rows["vo"][3], "ok");
  // the table rounds to four decimals (half a last digit: 5e-5 m), the csv to six digits
  EXPECT_NEAR(std::stod(rows["vo"][4]), std::stod(vo_cell), 5e-5 + 1e-7) << "csv " << rows["vo"][4];
  EXPECT_EQ(rows["doaslam"][3], "failed");
  EXPECT_EQ(rows["doaslam"][4], "") << "a failed run has no ATE";
  EXPECT_TRUE(std::filesystem::exists(tmp.Path() / "r" / "report.html"));
}

TEST(LeaderboardCli, BadInputExitsWith2) {
  doaslam::testing::TempDir tmp;
  const CliRun bad = Doaslam("leaderboard " + kTumSlice.string() + " --methods vo,orbslam -o " +
                             (tmp.Path() / "r").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--methods: unknown method 'orbslam'"), std::string::npos) << bad.output;

  const auto expect_bad = [&](const std::string& args, const std::string& message) {
    const CliRun run = Doaslam("leaderboard " + args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_NE(run.output.find(message), std::string::npos) << run.output;
  };
  expect_bad(tmp.Path().string() + " -o " + (tmp.Path() / "r").string(),
             "is neither a sequence nor a folder of sequences");
  // vo+doa:dprtf is vo+doa: both would share one run folder
  expect_bad(kTumSlice.string() + " --methods vo+doa,vo+doa:dprtf -o " + (tmp.Path() / "r").string(),
             "--methods: 'vo+doa:dprtf' is listed twice (as vo+doa)");
  expect_bad(kTumSlice.string() + " --methods vo,,doaslam -o " + (tmp.Path() / "r").string(),
             "--methods 'vo,,doaslam': entry 2 is empty; expected comma-separated method names");
  expect_bad(kTumSlice.string() + " --methods '' -o " + (tmp.Path() / "r").string(),
             "--methods '': entry 1 is empty");
  std::filesystem::create_directories(tmp.Path() / "a");
  std::filesystem::create_directories(tmp.Path() / "b");
  std::filesystem::create_directory_symlink(std::filesystem::absolute(kTumSlice), tmp.Path() / "a" / "s");
  std::filesystem::create_directory_symlink(std::filesystem::absolute(kTumSlice), tmp.Path() / "b" / "s");
  expect_bad((tmp.Path() / "a" / "s").string() + " " + (tmp.Path() / "b" / "s").string() + " --methods vo -o " +
                 (tmp.Path() / "r").string(),
             "are both named 's': the report needs distinct folder names");
  const auto file = tmp.Path() / "file";
  std::ofstream(file) << "x";
  expect_bad(kTumSlice.string() + " --methods vo -o " + file.string(), "-o " + file.string() + ": exists and is not a folder");
  // every sequence is opened before the first run: a broken one after the slice fails before vo
  // runs on the slice
  std::filesystem::create_directories(tmp.Path() / "broken");
  for (const char* list : {"rgb.txt", "depth.txt"}) {
    std::filesystem::copy_file(kTumSlice / list, tmp.Path() / "broken" / list);
  }
  for (const char* folder : {"rgb", "depth"}) {
    std::filesystem::create_directory_symlink(std::filesystem::absolute(kTumSlice / folder),
                                              tmp.Path() / "broken" / folder);
  }
  std::ofstream(tmp.Path() / "broken" / "groundtruth.txt") << "1305031102.175304 0 0 0 0 0 0 1\n1 2\n";
  expect_bad(kTumSlice.string() + " " + (tmp.Path() / "broken").string() + " --methods vo -o " +
                 (tmp.Path() / "r").string(),
             (tmp.Path() / "broken" / "groundtruth.txt").string() + ":2: expected 8 numbers, got 2");
  EXPECT_FALSE(std::filesystem::exists(tmp.Path() / "r")) << "nothing written for bad input";
}

// An image that cannot be read stops the leaderboard (it is no result of a method): the report
// folder the call made is gone with it, and one that existed keeps no folder of the failed run.
TEST(LeaderboardCli, AnUnreadableImageLeavesNoReportFolder) {
  namespace fs = std::filesystem;
  doaslam::testing::TempDir tmp;
  const auto seq = tmp.Path() / "garbled";
  fs::create_directories(seq / "rgb");
  for (const char* name : {"rgb.txt", "depth.txt", "groundtruth.txt"}) {
    fs::copy_file(kTumSlice / name, seq / name);
  }
  fs::create_directory_symlink(fs::absolute(kTumSlice / "depth"), seq / "depth");
  for (const auto& e : fs::directory_iterator(kTumSlice / "rgb")) {
    fs::create_symlink(fs::absolute(e.path()), seq / "rgb" / e.path().filename());
  }
  // an image from the middle of rgb.txt, which the association keeps
  std::ifstream list(seq / "rgb.txt");
  std::string line, t, image;
  for (int k = 0; k < 60 && std::getline(list, line);) {
    if (!line.empty() && line[0] != '#') ++k;
  }
  std::istringstream(line) >> t >> image;
  const auto garbled = seq / image;
  fs::remove(garbled);
  std::ofstream(garbled) << "not a png";
  const std::string message = "cannot read image '" + garbled.string() + "'";

  const std::string leaderboard = "leaderboard " + seq.string() + " --methods vo -o ";
  const CliRun fresh = Doaslam(leaderboard + (tmp.Path() / "r").string());
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_NE(fresh.output.find(message), std::string::npos) << fresh.output;
  EXPECT_FALSE(fs::exists(tmp.Path() / "r"));

  fs::create_directories(tmp.Path() / "old");
  const CliRun existing = Doaslam(leaderboard + (tmp.Path() / "old").string());
  EXPECT_EQ(existing.exit_code, 2);
  EXPECT_NE(existing.output.find(message), std::string::npos) << existing.output;
  EXPECT_FALSE(fs::exists(tmp.Path() / "old" / "runs" / "garbled" / "vo"));
}

}  // namespace
