// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/leaderboard.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace doaslam::eval {
namespace {

ErrorStatistics Rmse(double rmse) {
  ErrorStatistics s;
  s.rmse = s.mean = s.median = s.max = rmse;
  s.count = 10;
  return s;
}

std::vector<MethodResult> Results() {
  MethodResult vo{.sequence = "mo1", .method = "vo", .ate_m = Rmse(0.30), .frames = 600,
                  .lost_frames = 2, .vo_fps = 80.0, .pipeline_fps = 75.0};
  MethodResult ds{.sequence = "mo1", .method = "doaslam", .ate_m = Rmse(0.05), .frames = 600,
                  .uninitialised_frames = 24, .vo_fps = 82.0, .pipeline_fps = 70.0,
                  .doa_realtime_factor = 0.03};
  ds.doa = DoaMetrics{.matched = 90, .mae_deg = 2.5, .miss_rate = 0.1, .false_alarm_rate = 0.04,
                      .false_alarms_per_s = 0.5};
  MethodResult failed{.sequence = "sp1", .method = "doaslam", .failure = "no audio"};
  MethodResult sp1_vo{.sequence = "sp1", .method = "vo", .frames = 300, .vo_fps = 90.0, .pipeline_fps = 88.0};
  return {vo, ds, failed, sp1_vo};
}

TEST(Leaderboard, MarkdownTablesInThePapersLayout) {
  const std::string md = LeaderboardMarkdown(Results(), {"vo", "doaslam"});
  EXPECT_NE(md.find("| sequence | vo | doaslam |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mo1 | 0.3000 | **0.0500** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sp1 | n/a | failed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| vo | 85.0 | 81.5 | – | 2 / 900 | 0 / 900 |"), std::string::npos) << md;  // medians
  EXPECT_NE(md.find("| doaslam | 82.0 | 70.0 | 0.0300 | 0 / 600 | 24 / 600 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| doaslam | 2.50 | 10.0 | 4.0 | 0.50 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("nan"), std::string::npos);
}

// a: doaslam at 1/6 of vo and 1.25 x the oracle; b: twice vo and 4 x the oracle; c: doaslam
// failed; d: vo's ATE is 0, so no ratio
TEST(Leaderboard, RatiosToVoAndTheOracleOverTheSequencesWhereBothHaveAnAte) {
  const auto run = [](const std::string& seq, const std::string& method, double ate_m) {
    return MethodResult{.sequence = seq, .method = method, .ate_m = Rmse(ate_m), .frames = 10};
  };
  std::vector<MethodResult> results = {run("a", "vo", 0.3),   run("a", "doaslam", 0.05),  run("a", "vo+oracle", 0.04),
                                       run("b", "vo", 0.01),  run("b", "doaslam", 0.02),  run("b", "vo+oracle", 0.005),
                                       run("c", "vo", 0.1),   run("c", "vo+oracle", 0.01), run("d", "vo", 0.0),
                                       run("d", "doaslam", 0.01)};
  results.push_back({.sequence = "c", .method = "doaslam", .failure = "no audio"});
  const std::string md = LeaderboardMarkdown(results, {"vo", "doaslam", "vo+oracle"});
  EXPECT_NE(md.find("| method | ATE < vo | ATE ≤ ⅓ vo | geometric mean of ATE / vo | ATE ≤ 1.3 × vo+oracle | "
                    "geometric mean of ATE / vo+oracle |"),
            std::string::npos)
      << md;
  // sqrt(1/6 * 2) = 0.577, sqrt(1.25 * 4) = 2.24
  EXPECT_NE(md.find("| doaslam | 1 / 2 | 1 / 2 | 0.577 | 1 / 2 | 2.24 |"), std::string::npos) << md;
  // cbrt(0.04/0.3 * 0.5 * 0.1) = 0.188; the oracle's own row has no ratio to itself, vo has no row
  EXPECT_NE(md.find("| vo+oracle | 3 / 3 | 2 / 3 | 0.188 | – | – |"), std::string::npos) << md;
  const auto begin = md.find("### ATE against"), end = md.find("### Speed");
  ASSERT_LT(begin, end);
  EXPECT_EQ(md.substr(begin, end - begin).find("\n| vo |"), std::string::npos) << md;
}

// sp1 simulated with three seeds (doaslam failed on one), mo1 with one, and a recording
TEST(Leaderboard, MedianAndRangeOverTheSeedsOfEachScenario) {
  const auto run = [](const std::string& seq, const std::string& scenario, const std::string& method, double ate_m) {
    return MethodResult{.sequence = seq, .scenario = scenario, .method = method, .ate_m = Rmse(ate_m), .frames = 10};
  };
  std::vector<MethodResult> results = {
      run("sp1", "sp1", "vo", 0.003),          run("sp1", "sp1", "doaslam", 0.002),
      run("sp1-seed101", "sp1", "vo", 0.010),  run("sp1-seed101", "sp1", "doaslam", 0.020),
      run("sp1-seed102", "sp1", "vo", 0.004),  run("mo1", "mo1", "vo", 0.3),
      run("mo1", "mo1", "doaslam", 0.05),      run("tum", "", "vo", 0.02)};
  results.push_back({.sequence = "sp1-seed102", .scenario = "sp1", .method = "doaslam", .failure = "lost"});
  const std::string md = LeaderboardMarkdown(results, {"vo", "doaslam"});
  EXPECT_NE(md.find("| scenario (sequences) | vo | doaslam |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sp1 (3) | **0.0040** [0.0030, 0.0100] | 0.0110 [0.0020, 0.0200] (2) |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("| mo1 ("), std::string::npos) << md;  // one seed: the per-sequence table says it all
  EXPECT_EQ(md.find("| tum ("), std::string::npos) << md;

  const std::vector<MethodResult> one_seed = {results[0], results[1], results[5], results[6]};
  EXPECT_EQ(LeaderboardMarkdown(one_seed, {"vo", "doaslam"}).find("over seeds"), std::string::npos);
}

TEST(Leaderboard, CsvHasOneRowPerResultAndEmptyCellsForAbsentValues) {
  const std::string csv = LeaderboardCsv(Results());
  std::istringstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("sequence,scenario,method,status,ate_rmse_m", 0), 0u);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_NE(csv.find("sp1,,doaslam,failed,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("mo1,,doaslam,ok,0.05,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",600,0,24,82,70,"), std::string::npos) << csv;  // frames, lost, before start
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

// Zones scored over images where nothing was masked and no sounding robot was in view have no
// precision, recall or IoU: the cells are empty (CSV) and "–" (Markdown), never 0.
TEST(Leaderboard, ZoneScoresWithNothingToScoreAreAbsentNotZero) {
  MethodResult r{.sequence = "static", .method = "doaslam", .ate_m = Rmse(0.002), .frames = 90};
  r.zones = MaskScores{};
  r.moving_inlier_share = 0.0;
  const std::string csv = LeaderboardCsv({r});
  EXPECT_NE(csv.find(",,,,0\n"), std::string::npos) << csv;  // precision, recall, IoU; share 0
  const std::string md = LeaderboardMarkdown({r}, {"doaslam"});
  EXPECT_NE(md.find("| static | doaslam | – | – | – | 0.00 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace doaslam::eval
