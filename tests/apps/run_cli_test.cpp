// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam run --method vo` end to end on the TUM slice, and its input checks (exit code 2).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "support/temp_dir.hpp"

namespace doaslam {
namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

const std::filesystem::path kSlice = "../shared/data/tum_fr1_xyz_120";

int CountLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// the slice's calibration with one field changed, as a calibration.yaml in `dir`
std::filesystem::path CalibrationWith(const testing::TempDir& dir, double depth_scale, int width) {
  std::string note;
  dataset::Calibration calib = dataset::TumDefaultCalibration(kSlice, &note);
  calib.depth_scale = depth_scale;
  calib.camera.width = width;
  const auto file = dir.Path() / "calibration.yaml";
  dataset::WriteCalibration(file, calib);
  return file;
}

TEST(RunCli, VoOnTheTumSliceWritesAPosePerFrameAndStats) {
  testing::TempDir dir;
  const auto traj = dir.Path() / "traj.txt";
  const auto stats = dir.Path() / "stats.csv";
  const CliRun run = Doaslam("run " + kSlice.string() + " --method vo -o " + traj.string() +
                                " --stats " + stats.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "lost 0")) << run.output;
  EXPECT_EQ(dataset::ReadTumTrajectory(traj).size(), 114u);
  EXPECT_EQ(CountLines(stats), 115);  // header + one line per frame
}

TEST(RunCli, UnknownMethodIsBadUsage) {
  const CliRun run = Doaslam("run " + kSlice.string() + " --method orbslam");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--method")) << run.output;
}

TEST(RunCli, SourceRadiusOutsideItsRangeIsBadInput) {
  testing::TempDir dir;
  const auto traj = dir.Path() / "t.txt";
  for (const std::string radius : {"0", "-0.3", "7"}) {
    const CliRun run = Doaslam("run " + kSlice.string() + " --method doaslam --source-radius " + radius +
                               " -o " + traj.string());
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_TRUE(Contains(run.output, "--source-radius " + radius + ": expected a half-width in (0, 5] m"))
        << run.output;
    EXPECT_FALSE(std::filesystem::exists(traj));
  }
}

// a sequence shorter than the DOA warm-up gives no pose, and run says so
TEST(RunCli, NoPoseAtAllIsAWarning) {
  testing::TempDir dir;
  const auto seq = dir.Path() / "short";
  const CliRun sim = Doaslam("simulate mo1 --duration 0.5 --width 320 --height 240 -o " + seq.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto traj = dir.Path() / "t.txt";
  const CliRun run = Doaslam("run " + seq.string() + " --method doaslam -o " + traj.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "not initialised 15")) << run.output;
  EXPECT_TRUE(Contains(run.output, "warning: no image got a pose")) << run.output;
  EXPECT_TRUE(dataset::ReadTumTrajectory(traj).empty());
  const CliRun vo = Doaslam("run " + seq.string() + " --method vo -o " + traj.string());
  EXPECT_FALSE(Contains(vo.output, "no image got a pose")) << vo.output;
  EXPECT_EQ(dataset::ReadTumTrajectory(traj).size(), 15u);
}

TEST(RunCli, WrongDepthScaleExitsWith2AndNamesIt) {
  testing::TempDir dir;
  const auto calib = CalibrationWith(dir, 5.0, 640);  // depth 1000x too large
  const CliRun run = Doaslam("run " + kSlice.string() + " --method vo --calibration " +
                                calib.string() + " -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "depth_scale")) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "t.txt"));
}

TEST(RunCli, ImageSizeDifferentFromCalibrationExitsWith2) {
  testing::TempDir dir;
  const auto calib = CalibrationWith(dir, 5000.0, 320);
  const CliRun run = Doaslam("run " + kSlice.string() + " --method vo --calibration " +
                                calib.string() + " -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "640x480")) << run.output;
}

TEST(RunCli, SequenceWithoutDepthExitsWith2) {
  testing::TempDir dir;
  const auto seq = dir.Path() / "fr1_nodepth";
  std::filesystem::create_directories(seq);
  std::filesystem::create_directory_symlink(std::filesystem::absolute(kSlice / "rgb"), seq / "rgb");
  std::filesystem::copy_file(kSlice / "rgb.txt", seq / "rgb.txt");
  std::ofstream(seq / "depth.txt") << "# timestamp filename\n";
  const CliRun run =
      Doaslam("run " + seq.string() + " --method vo -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "depth")) << run.output;
}

}  // namespace
}  // namespace doaslam
