// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam run --method vo` end to end on the TUM slice, and its input checks (exit code 2);
// `doaslam run --doa` with a weight map from `doaslam doa`.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "support/csv_cells.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace doaslam {
namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
using doaslam::testing::kTumSlice;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

int CountLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// the slice's calibration with one field changed, as a calibration.yaml in `dir`
std::filesystem::path CalibrationWith(const testing::TempDir& dir, double depth_scale, int width) {
  std::string note;
  dataset::Calibration calib = dataset::TumDefaultCalibration(kTumSlice, &note);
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
  const CliRun run = Doaslam("run " + kTumSlice.string() + " --method vo -o " + traj.string() +
                                " --stats " + stats.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "lost 0")) << run.output;
  EXPECT_EQ(dataset::ReadTumTrajectory(traj).size(), 114u);
  EXPECT_EQ(CountLines(stats), 115);  // header + one line per frame
}

TEST(RunCli, DoaForAMethodWithoutZonesIsBadUsage) {
  testing::TempDir dir;
  const auto doa = dir.Write("doa.txt", "# timestamp_s azimuth_deg weight\n1305031102.2 10 0.2\n");
  const CliRun run = Doaslam("run " + kTumSlice.string() + " --method vo+oracle --doa " + doa.string() + " -o " +
                             (dir.Path() / "traj.txt").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--doa " + doa.string() + ": method 'vo+oracle' uses no DOA")) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "traj.txt"));
}

TEST(RunCli, UnknownMethodIsBadUsage) {
  const CliRun run = Doaslam("run " + kTumSlice.string() + " --method orbslam");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--method: unknown method 'orbslam' (known: vo, vo+doa, doaslam")) << run.output;
  const CliRun unmasked = Doaslam("run " + kTumSlice.string() + " --method vo+confirmed");
  EXPECT_EQ(unmasked.exit_code, 2);
  EXPECT_TRUE(Contains(unmasked.output, "method 'vo+confirmed': 'vo' has no mask for '+confirmed'"))
      << unmasked.output;
}

TEST(RunCli, SourceRadiusOutsideItsRangeIsBadInput) {
  testing::TempDir dir;
  const auto traj = dir.Path() / "t.txt";
  for (const std::string radius : {"0", "-0.3", "7"}) {
    const CliRun run = Doaslam("run " + kTumSlice.string() + " --method doaslam --source-radius " + radius +
                               " -o " + traj.string());
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_TRUE(Contains(run.output, "--source-radius " + radius + ": expected a half-width in (0, 5] m"))
        << run.output;
    EXPECT_FALSE(std::filesystem::exists(traj));
  }
}

TEST(RunCli, BadAssociationOrMaskFolderIsBadUsage) {
  testing::TempDir dir;
  const auto traj = dir.Path() / "t.txt";
  const CliRun association = Doaslam("run " + kTumSlice.string() + " --association near -o " + traj.string());
  EXPECT_EQ(association.exit_code, 2);
  EXPECT_TRUE(Contains(association.output, "--association: DOA association 'near': expected nearest or union"))
      << association.output;
  const auto file = dir.Write("masks", "not a folder");
  const CliRun masks = Doaslam("run " + kTumSlice.string() + " --masks " + file.string() + " -o " + traj.string());
  EXPECT_EQ(masks.exit_code, 2);
  EXPECT_TRUE(Contains(masks.output, "--masks " + file.string() + ": exists and is not a folder")) << masks.output;
  EXPECT_FALSE(std::filesystem::exists(traj));
}

// a sequence shorter than the DOA warm-up gives no pose, and run says so
// mo1 for 0.5 s at 320x240 (15 images, before the DOA methods' warm-up ends) in dir/short
std::filesystem::path SimulateShortMo1(const testing::TempDir& dir) {
  const auto seq = dir.Path() / "short";
  const CliRun sim = Doaslam("simulate mo1 --duration 0.5 --width 320 --height 240 -o " + seq.string());
  EXPECT_EQ(sim.exit_code, 0) << sim.output;
  return seq;
}

TEST(RunCli, NoPoseAtAllIsAWarning) {
  testing::TempDir dir;
  const auto seq = SimulateShortMo1(dir);
  ASSERT_TRUE(std::filesystem::exists(seq / "rgb.txt")) << "the simulation failed";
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

std::string ReadAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// vo+oracle needs the instance mask of every image: one missing from mask.txt is named, exit 2
TEST(RunCli, OracleWithoutTheMaskOfAnImageExitsWith2AndNamesIt) {
  testing::TempDir dir;
  const auto seq = SimulateShortMo1(dir);
  ASSERT_TRUE(std::filesystem::exists(seq / "rgb.txt")) << "the simulation failed";
  std::string kept;
  {
    std::ifstream in(seq / "mask.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("0.1 ", 0) != 0) kept += line + "\n";  // drops the mask of the image at 0.1 s
    }
  }
  std::ofstream(seq / "mask.txt") << kept;
  const auto traj = dir.Path() / "t.txt";
  const CliRun run = Doaslam("run " + seq.string() + " --method vo+oracle -o " + traj.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, (seq / "mask.txt").string() + " lists no mask within 1 ms of the image "
                                   "rgb/0.100000.png (t = 0.100000 s), which vo+oracle needs"))
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(traj));
}

// An output path that is a file or an image folder of the input sequence is refused before
// anything runs: -o SEQ/groundtruth.txt replaced the ground truth with the estimate, and --masks
// SEQ/mask wrote exclusion masks over the instance masks (both are named by timestamp).
TEST(RunCli, OutputsIntoTheInputSequenceAreRefused) {
  testing::TempDir dir;
  const auto seq = SimulateShortMo1(dir);
  ASSERT_TRUE(std::filesystem::exists(seq / "rgb.txt")) << "the simulation failed";
  const std::string groundtruth = ReadAll(seq / "groundtruth.txt"), mask = ReadAll(seq / "mask" / "0.000000.png");
  const std::pair<std::string, std::string> refused[] = {
      {"run " + seq.string() + " --method vo -o " + (seq / "groundtruth.txt").string(),
       "-o " + (seq / "groundtruth.txt").string()},
      {"run " + seq.string() + " --method doaslam --masks " + (seq / "mask").string() + " -o " +
           (dir.Path() / "t.txt").string(),
       "--masks " + (seq / "mask").string()},
      {"run " + seq.string() + " --method vo --stats " + (seq / "rgb" / "stats.csv").string(),
       "--stats " + (seq / "rgb" / "stats.csv").string()},
      {"doa " + seq.string() + " --sources robots -o " + (seq / "doa_groundtruth.txt").string(),
       "-o " + (seq / "doa_groundtruth.txt").string()},
  };
  for (const auto& [command, option] : refused) {
    const CliRun run = Doaslam(command);
    EXPECT_EQ(run.exit_code, 2) << command << "\n" << run.output;
    EXPECT_TRUE(Contains(run.output, option + ": would write over the input sequence")) << run.output;
  }
  EXPECT_EQ(ReadAll(seq / "groundtruth.txt"), groundtruth);
  EXPECT_EQ(ReadAll(seq / "mask" / "0.000000.png"), mask);
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "t.txt"));
  EXPECT_FALSE(std::filesystem::exists(seq / "rgb" / "stats.csv"));
  // beside its files, the sequence folder takes outputs
  const CliRun beside = Doaslam("run " + seq.string() + " --method vo -o " + (seq / "vo.txt").string());
  EXPECT_EQ(beside.exit_code, 0) << beside.output;
  EXPECT_TRUE(std::filesystem::exists(seq / "vo.txt"));
}

// A depth scale of 5 units/m instead of the slice's 5000 makes the depth 1000x too large. The run
// names the first depth image's median depth (over every 4th pixel of every 4th row, as the check
// samples it; computed here from the slice read with that calibration), the accepted range and the
// calibration file to fix.
TEST(RunCli, WrongDepthScaleExitsWith2AndNamesIt) {
  testing::TempDir dir;
  const auto calib = CalibrationWith(dir, 5.0, 640);  // depth 1000x too large
  const CliRun run = Doaslam("run " + kTumSlice.string() + " --method vo --calibration " +
                                calib.string() + " -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  const auto seq = dataset::Sequence::Open(kTumSlice, {.calibration = calib});
  const cv::Mat depth_m = seq.LoadDepth_m(0);
  std::vector<float> valid;
  for (int v = 0; v < depth_m.rows; v += 4) {
    for (int u = 0; u < depth_m.cols; u += 4) {
      if (depth_m.at<float>(v, u) > 0.f) valid.push_back(depth_m.at<float>(v, u));
    }
  }
  ASSERT_FALSE(valid.empty());
  std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2), valid.end());
  const float median_m = valid[valid.size() / 2];
  EXPECT_GT(median_m, 20.f) << "a room's depth at a 1000x scale";
  char median[32];
  std::snprintf(median, sizeof(median), "%.4g", median_m);
  EXPECT_TRUE(Contains(run.output, "sequence '" + kTumSlice.string() + "': median depth of " +
                                       seq.Frames()[0].depth_path + " is " + median +
                                       " m, outside 0.05..20 m; check depth_scale in the "
                                       "calibration (" + calib.string() + ")"))
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "t.txt"));
}

// A calibration 320 px wide against the slice's 640x480 images: the first colour image of rgb.txt,
// its size and the calibration's, with the file that says so.
TEST(RunCli, ImageSizeDifferentFromCalibrationExitsWith2) {
  testing::TempDir dir;
  const auto calib = CalibrationWith(dir, 5000.0, 320);
  const CliRun run = Doaslam("run " + kTumSlice.string() + " --method vo --calibration " +
                                calib.string() + " -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  const auto first_rgb = kTumSlice / dataset::ReadTumList(kTumSlice / "rgb.txt").front().path;
  EXPECT_TRUE(Contains(run.output, "'" + first_rgb.string() + "' is 640x480 but the calibration (" +
                                       calib.string() + ") says 320x480"))
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "t.txt"));
}

TEST(RunCli, SequenceWithoutDepthExitsWith2) {
  testing::TempDir dir;
  const auto seq = dir.Path() / "fr1_nodepth";
  std::filesystem::create_directories(seq);
  std::filesystem::create_directory_symlink(std::filesystem::absolute(kTumSlice / "rgb"), seq / "rgb");
  std::filesystem::copy_file(kTumSlice / "rgb.txt", seq / "rgb.txt");
  std::ofstream(seq / "depth.txt") << "# timestamp filename\n";
  const CliRun run =
      Doaslam("run " + seq.string() + " --method vo -o " + (dir.Path() / "t.txt").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "has no associated rgb/depth pairs (is depth.txt empty or missing?)"))
      << run.output;
}

// The weight map of `doaslam doa --sources robots` gives `doaslam run --doa` what a run on the
// audio has: the same adaptive zones, so the same trajectory byte for byte. A doa.txt gives only
// the peaks, from which the zones cannot grow over the weights. A map of another grid, and peaks
// that fall outside the images' time span, are refused.
TEST(RunCli, DoaWeightMapReproducesTheRunOnTheAudio) {
  testing::TempDir dir;
  const auto seq = dir.Path() / "mo3";
  CliRun sim = Doaslam("simulate mo3 --duration 3 --width 320 --height 240 -o " + seq.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto weights = dir.Path() / "weights.csv", peaks = dir.Path() / "doa.txt";
  CliRun doa = Doaslam("doa " + seq.string() + " --sources robots -o " + peaks.string() + " --weights " +
                       weights.string());
  ASSERT_EQ(doa.exit_code, 0) << doa.output;
  const auto run = [&](const std::string& name, const std::string& extra) {
    const auto traj = dir.Path() / (name + ".txt");
    const CliRun r = Doaslam("run " + seq.string() + " --method doaslam -o " + traj.string() + " --stats " +
                             (dir.Path() / (name + ".csv")).string() + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ReadAll(traj);
  };
  const std::string on_audio = run("audio", ""), from_map = run("map", " --doa " + weights.string());
  run("peaks", " --doa " + peaks.string());
  ASSERT_GT(CountLines(dir.Path() / "audio.txt"), 50);
  EXPECT_EQ(from_map, on_audio);
  // the masked pixels of the sounding robot (column sounding_px_masked of the stats) are the
  // same with the map, not with the peaks alone
  const auto masked_px = [&](const std::string& name) {
    std::ifstream in(dir.Path() / (name + ".csv"));
    std::string line;
    std::getline(in, line);
    const auto header = testing::CsvCells(line);
    const auto column = static_cast<std::size_t>(
        std::find(header.begin(), header.end(), "sounding_px_masked") - header.begin());
    EXPECT_LT(column, header.size()) << line;
    long long total = 0;
    while (std::getline(in, line)) {
      const auto cells = testing::CsvCells(line);
      if (column < cells.size() && !cells[column].empty()) total += std::stoll(cells[column]);
    }
    return total;
  };
  EXPECT_GT(masked_px("audio"), 0);
  EXPECT_EQ(masked_px("map"), masked_px("audio"));
  EXPECT_NE(masked_px("peaks"), masked_px("audio"));

  const auto other = dir.Write("other.csv", "timestamp_s,-90,0,90\n0.5,0.2,0.5,0.3\n");
  const CliRun bad = Doaslam("run " + seq.string() + " --method doaslam --doa " + other.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.output, other.string() + ": the weight map has 3 azimuths from -90 to 90 deg; the "
                                   "localiser's candidates are 72 azimuths from -175 to 180 deg"))
      << bad.output;
  const auto broken = dir.Write("broken.csv", "timestamp_s,-90,0,90\n0.5,0.2,0.5\n");
  const CliRun bad_row = Doaslam("run " + seq.string() + " --method doaslam --doa " + broken.string());
  EXPECT_EQ(bad_row.exit_code, 2);
  EXPECT_TRUE(Contains(bad_row.output, broken.string() + ":2: expected 4 numbers, got 3")) << bad_row.output;

  // peaks stamped 1000 s late (another clock) would give no image a zone: refused, nothing written
  const auto late = dir.Write("late.txt", "1000.5 10 0.3\n1000.6 12 0.3\n");
  const auto late_traj = dir.Path() / "late_traj.txt";
  const CliRun off_clock = Doaslam("run " + seq.string() + " --method doaslam --doa " + late.string() + " -o " +
                                   late_traj.string());
  EXPECT_EQ(off_clock.exit_code, 2);
  EXPECT_TRUE(Contains(off_clock.output, late.string() + ": its DOA frames (1000.500 to 1000.600 s) fall outside "
                                         "the images (0.000 to 2.967 s)"))
      << off_clock.output;
  EXPECT_FALSE(std::filesystem::exists(late_traj));
  // a doa.txt without any detection is valid (nothing was heard) but said
  const auto silent = dir.Write("silent.txt", "# timestamp_s azimuth_deg weight\n");
  const CliRun unheard = Doaslam("run " + seq.string() + " --method doaslam --doa " + silent.string() + " -o " +
                                 (dir.Path() / "silent_traj.txt").string());
  EXPECT_EQ(unheard.exit_code, 0) << unheard.output;
  EXPECT_TRUE(Contains(unheard.output, "warning: " + silent.string() + " holds no DOA frame: no image gets a zone"))
      << unheard.output;
}

// Replayed at sensor rate the run reports its dropped images: "realtime: N of 90 images dropped"
// (3 s at 30 Hz), and N is the number of rows with dropped = 1 in --stats. How many are dropped
// depends on how fast the machine is, so N itself is not bounded here. A dropped image has no
// odometry time (total_ms 0) and no mask, so its zone score (sounding_px, sounding_px_masked) is
// empty.
TEST(RunCli, RealtimeReportsDroppedImages) {
  testing::TempDir dir;
  const auto seq = dir.Path() / "mo3";
  ASSERT_EQ(Doaslam("simulate mo3 --duration 3 --width 320 --height 240 -o " + seq.string()).exit_code, 0);
  const auto stats = dir.Path() / "live.csv";
  const CliRun live = Doaslam("run " + seq.string() + " --method doaslam --realtime -o " +
                              (dir.Path() / "live.txt").string() + " --stats " + stats.string());
  ASSERT_EQ(live.exit_code, 0) << live.output;
  const std::regex line(R"(\nrealtime: (\d+) of 90 images dropped\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(live.output, m, line)) << live.output;
  const int reported = std::stoi(m[1].str());

  std::ifstream in(stats);
  std::string row;
  ASSERT_TRUE(std::getline(in, row));
  ASSERT_EQ(row, "frame,t_s,state,features,matched,inliers,local_points,keyframe,extract_ms,"
                 "track_ms,local_map_ms,mapping_ms,local_ba_ms,total_ms,inliers_on_moving,"
                 "sounding_px,sounding_px_masked,dropped,mask_lifted,too_fast");
  int rows = 0, dropped = 0;
  while (std::getline(in, row)) {
    const std::vector<std::string> cells = testing::CsvCells(row);
    ASSERT_EQ(cells.size(), 20u) << row;
    ++rows;
    ASSERT_TRUE(cells[17] == "0" || cells[17] == "1") << row;
    if (cells[17] == "0") continue;
    ++dropped;
    EXPECT_EQ(cells[13], "0.000") << row;
    EXPECT_TRUE(cells[15].empty() && cells[16].empty()) << row;
  }
  EXPECT_EQ(rows, 90);
  EXPECT_EQ(reported, dropped) << live.output;
}

}  // namespace
}  // namespace doaslam
