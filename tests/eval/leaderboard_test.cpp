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

TEST(Leaderboard, CsvHasOneRowPerResultAndEmptyCellsForAbsentValues) {
  const std::string csv = LeaderboardCsv(Results());
  std::istringstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("sequence,method,status,ate_rmse_m", 0), 0u);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_NE(csv.find("sp1,doaslam,failed,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("mo1,doaslam,ok,0.05,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",600,0,24,82,70,"), std::string::npos) << csv;  // frames, lost, before start
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace doaslam::eval
