// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam run --max-speed` and `--local-ba` on the TUM slice: the options reach the odometry, and
// bad values exit with 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "support/cli_run.hpp"
#include "support/csv_cells.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace doaslam {
namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
using doaslam::testing::kTumSlice;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;
namespace fs = std::filesystem;

// The slice with images first_cut..last_cut-1 taken out and the later ones moved back in time to
// follow on at the camera's rate: the camera jumps in one image interval by as much as it moved
// over the images taken out. The folder name keeps "fr1" for the freiburg1 intrinsics.
struct Spliced {
  fs::path dir;
  double cut_from_s = 0.0;  // images from here on were recorded shift_s later
  double shift_s = 0.0;
  double RecordedAt_s(double t_s) const { return t_s < cut_from_s ? t_s : t_s + shift_s; }
};

Spliced SplicedSlice(const testing::TempDir& dir, int first_cut, int last_cut) {
  const fs::path out = dir.Path() / "tum_fr1_xyz_spliced";
  fs::create_directories(out);
  fs::create_directory_symlink(fs::absolute(kTumSlice / "rgb"), out / "rgb");
  fs::create_directory_symlink(fs::absolute(kTumSlice / "depth"), out / "depth");
  const auto rgb = dataset::ReadTumList(kTumSlice / "rgb.txt");
  const double cut_from_s = rgb[static_cast<std::size_t>(first_cut)].t_s - 0.005;
  const double cut_to_s = rgb[static_cast<std::size_t>(last_cut)].t_s - 0.005;
  const double shift_s = cut_to_s - cut_from_s;
  for (const std::string name : {"rgb.txt", "depth.txt"}) {
    std::vector<dataset::StampedPath> kept;
    for (const dataset::StampedPath& entry : dataset::ReadTumList(kTumSlice / name)) {
      if (entry.t_s < cut_from_s) kept.push_back(entry);
      if (entry.t_s >= cut_to_s) kept.push_back({entry.t_s - shift_s, entry.path});
    }
    dataset::WriteTumList(out / name, "spliced from " + name + " of the TUM slice", kept);
  }
  return {out, cut_from_s, shift_s};
}

// ground-truth camera position nearest in time
Eigen::Vector3d TruePosition(const Trajectory& truth, double t_s) {
  const auto nearest = std::min_element(truth.begin(), truth.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.t_s - t_s) < std::abs(b.t_s - t_s);
  });
  return nearest->world_from_body.translation();
}

struct StatsRow {
  std::string state;
  bool too_fast = false;
  double local_ba_ms = 0.0;
  bool keyframe = false;
};

std::vector<StatsRow> ReadStats(const fs::path& file) {
  std::vector<StatsRow> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = testing::CsvCells(line);
    EXPECT_EQ(cells.size(), 20u) << line;
    if (cells.size() != 20u) continue;
    rows.push_back({.state = cells[2], .too_fast = cells[19] == "1",
                    .local_ba_ms = std::stod(cells[12]), .keyframe = cells[7] == "1"});
  }
  return rows;
}

// Images 50-89 taken out: between images 49 and 90 the camera jumps 0.30 m (ground truth) in
// one image interval, where it moves 17 mm otherwise. The motion model fails on image 90 (lost).
// The next image relocalises two intervals (0.067 s) after the last tracked pose, farther than
// 3 m/s x 0.067 s + 0.05 m = 0.25 m, and is refused; the one after it is allowed 0.35 m and
// relocalises. With --max-speed 0 the first relocalisation is taken.
TEST(RunOdometryOptionsCli, MaxSpeedRefusesAJumpOfARealRecordingUntilTheTimeAllowsIt) {
  testing::TempDir dir;
  const Spliced spliced = SplicedSlice(dir, 50, 90);
  const fs::path& seq = spliced.dir;
  const auto run = [&](const std::string& options, const std::string& tag) {
    const fs::path traj = dir.Path() / ("t" + tag + ".txt");
    const fs::path stats = dir.Path() / ("s" + tag + ".csv");
    const CliRun r = Doaslam("run " + seq.string() + options + " -o " + traj.string() +
                             " --stats " + stats.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return std::make_pair(ReadStats(stats), dataset::ReadTumTrajectory(traj));
  };
  const auto [bounded, bounded_traj] = run("", "3");
  const auto [unbounded, unbounded_traj] = run(" --max-speed 0", "0");
  ASSERT_EQ(bounded.size(), unbounded.size());
  ASSERT_EQ(bounded_traj.size(), bounded.size());  // vo has a pose for every image
  ASSERT_EQ(unbounded_traj.size(), unbounded.size());

  std::size_t refused = 0, first_refused = 0;
  for (std::size_t i = 0; i < bounded.size(); ++i) {
    if (!bounded[i].too_fast) continue;
    EXPECT_EQ(bounded[i].state, "lost") << i;
    if (refused++ == 0) first_refused = i;
  }
  EXPECT_EQ(refused, 1u);
  ASSERT_GE(first_refused, 2u);
  ASSERT_LT(first_refused + 1, bounded.size());
  // the image before the refused one is the first after the cut, which the motion model lost
  EXPECT_LT(bounded_traj[first_refused - 2].t_s, spliced.cut_from_s);
  EXPECT_GE(bounded_traj[first_refused - 1].t_s, spliced.cut_from_s);
  EXPECT_EQ(bounded[first_refused - 1].state, "lost");
  EXPECT_EQ(bounded[first_refused + 1].state, "relocalised");
  EXPECT_EQ(unbounded[first_refused].state, "relocalised");
  for (const StatsRow& row : unbounded) EXPECT_FALSE(row.too_fast);

  // both take up the pose across the jump: the distance from the last tracked pose is the
  // ground truth's between the times the two images were recorded
  const Trajectory truth = dataset::ReadTumTrajectory(kTumSlice / "groundtruth.txt");
  const auto jump_m = [&](const Trajectory& traj, std::size_t to) {
    const auto& a = traj[first_refused - 2];
    const auto& b = traj[to];
    const double true_m = (TruePosition(truth, spliced.RecordedAt_s(b.t_s)) -
                           TruePosition(truth, spliced.RecordedAt_s(a.t_s))).norm();
    const double estimated_m =
        (b.world_from_body.translation() - a.world_from_body.translation()).norm();
    std::printf("jump across the splice: %.3f m, ground truth %.3f m\n", estimated_m, true_m);
    EXPECT_GT(true_m, 0.25);
    EXPECT_NEAR(estimated_m, true_m, 0.02);
  };
  jump_m(bounded_traj, first_refused + 1);
  jump_m(unbounded_traj, first_refused);
}

TEST(RunOdometryOptionsCli, LocalBaRunsAtKeyframesOnlyWhenAsked) {
  testing::TempDir dir;
  const auto run = [&](const std::string& options, const std::string& tag) {
    const fs::path stats = dir.Path() / ("s" + tag + ".csv");
    const CliRun r = Doaslam("run " + kTumSlice.string() + options + " -o " +
                             (dir.Path() / ("t" + tag + ".txt")).string() + " --stats " +
                             stats.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ReadStats(stats);
  };
  int ba_keyframes = 0, keyframes = 0;
  for (const StatsRow& row : run(" --local-ba", "ba")) {
    if (!row.keyframe) {
      EXPECT_EQ(row.local_ba_ms, 0.0);
    }
    keyframes += row.keyframe ? 1 : 0;
    ba_keyframes += row.keyframe && row.local_ba_ms > 0.0 ? 1 : 0;
  }
  // keyframe 0 alone leaves the window nothing to refine
  EXPECT_GE(keyframes, 3);
  EXPECT_EQ(ba_keyframes, keyframes - 1);
  for (const StatsRow& row : run("", "plain")) EXPECT_EQ(row.local_ba_ms, 0.0);
}

TEST(RunOdometryOptionsCli, NegativeOrNonFiniteMaxSpeedIsBadInput) {
  testing::TempDir dir;
  const fs::path traj = dir.Path() / "t.txt";
  for (const std::string speed : {"-1", "inf"}) {
    const CliRun r = Doaslam("run " + kTumSlice.string() + " --max-speed " + speed + " -o " +
                             traj.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "--max-speed " + speed +
                                       ": expected a speed >= 0 m/s (0: no bound)"))
        << r.output;
    EXPECT_FALSE(fs::exists(traj));
  }
}

}  // namespace
}  // namespace doaslam
