// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The doaslam program as a user runs it: exit codes, messages, the info summary and eval.
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/dataset/trajectory_io.hpp"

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
  expect_bad("no-such-command", "The following argument was not expected: no-such-command");
  expect_bad("eval", "A subcommand is required");
  expect_bad("eval no-such-metric", "The following argument was not expected: no-such-metric");
  expect_bad("info", "SEQ is required");
  expect_bad("info " + kTumSlice.string() + " --max-diff -1", "--max-diff: must be > 0, got -1");
  expect_bad("info " + kTumSlice.string() + " --max-diff x", "--max-diff: expected a number, got 'x'");
}

TEST(Cli, InfoSummarisesTheTumSlice) {
  const CliRun run = Doaslam("info " + kTumSlice.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "TUM freiburg1 intrinsics")) << run.output;
  EXPECT_TRUE(Contains(run.output, "depth scale 5000, disparity sigma 1 px")) << run.output;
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

// `info` reads the first image of each list; `info --images` decodes every image a run reads, so a
// later one that is no PNG fails there rather than in the middle of a run.
TEST(Cli, InfoImagesDecodesEveryImageARunReads) {
  const CliRun slice = Doaslam("info " + kTumSlice.string() + " --images");
  ASSERT_EQ(slice.exit_code, 0) << slice.output;
  EXPECT_TRUE(
      Contains(slice.output, "images        114 rgb/depth pairs and 0 masks decoded, all 640x480"))
      << slice.output;

  doaslam::testing::TempDir tmp;
  doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(4, 2),
                                   tmp.Path() / "seq");
  const CliRun whole = Doaslam("info " + (tmp.Path() / "seq").string() + " --images");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_TRUE(
      Contains(whole.output, "images        4 rgb/depth pairs and 4 masks decoded, all 64x48"))
      << whole.output;
  const auto third = tmp.Path() / "seq" / "depth" / "1000.070667.png";
  ASSERT_TRUE(std::filesystem::exists(third));
  tmp.Write("seq/depth/1000.070667.png", "not a png");
  EXPECT_EQ(Doaslam("info " + (tmp.Path() / "seq").string()).exit_code, 0) << "first images only";
  const CliRun bad = Doaslam("info " + (tmp.Path() / "seq").string() + " --images");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.output, "cannot read image '" + third.string() + "'")) << bad.output;

  tmp.Write("seq/rgb.txt", "# timestamp filename\n");
  const CliRun no_images = Doaslam("info " + (tmp.Path() / "seq").string());
  EXPECT_TRUE(Contains(no_images.output, "warning: no rgb/depth pair")) << no_images.output;
}

// Every position of the TUM ground truth moved 1 cm along x (orientations kept). Without alignment
// each of the 497 pairs is exactly 1 cm apart: rmse, mean, median, min and max 0.010000 m, std 0.
// The default SE(3) alignment takes a constant offset out (ATE 0), and the motions between poses
// are unchanged by it (RPE 0): a shift of the whole trajectory is no error of its motion.
TEST(Cli, EvalAteAndRpeOfAShiftedTumGroundTruth) {
  doaslam::testing::TempDir tmp;
  const std::string gt = (kTumSlice / "groundtruth.txt").string();
  doaslam::Trajectory shifted = doaslam::dataset::ReadTumTrajectory(gt);
  ASSERT_EQ(shifted.size(), 497u);
  for (auto& pose : shifted) pose.world_from_body.translation().x() += 0.01;
  const std::string est = (tmp.Path() / "shifted.txt").string();
  doaslam::dataset::WriteTumTrajectory(est, shifted);

  const CliRun none = Doaslam("eval ate " + gt + " " + est + " --align none");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  for (const char* line : {"ate.rmse 0.010000 m\n", "ate.mean 0.010000 m\n",
                           "ate.median 0.010000 m\n", "ate.std 0.000000 m\n",
                           "ate.min 0.010000 m\n", "ate.max 0.010000 m\n",
                           "ate.sse 0.049700 m^2\n", "ate.pairs 497\n"}) {
    EXPECT_TRUE(Contains(none.output, line)) << line << " in\n" << none.output;
  }
  const CliRun json = Doaslam("eval ate " + gt + " " + est + " --align none --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  for (const char* key : {"rmse", "mean", "median", "min", "max"}) {
    EXPECT_NEAR(j.at(key).get<double>(), 0.01, 1e-9) << key << " in " << json.output;
  }
  EXPECT_NEAR(j.at("std").get<double>(), 0.0, 1e-9) << json.output;
  EXPECT_EQ(j.at("pairs").get<int>(), 497) << json.output;
  EXPECT_EQ(j.at("align").get<std::string>(), "none") << json.output;
  const CliRun aligned = Doaslam("eval ate " + gt + " " + est);
  ASSERT_EQ(aligned.exit_code, 0) << aligned.output;
  EXPECT_TRUE(Contains(aligned.output, "ate.rmse 0.000000 m\n")) << aligned.output;

  const CliRun rpe = Doaslam("eval rpe " + gt + " " + est + " --delta 1 --delta-unit s");
  ASSERT_EQ(rpe.exit_code, 0) << rpe.output;
  EXPECT_TRUE(Contains(rpe.output, "rpe.trans.rmse 0.000000 m\n")) << rpe.output;
  EXPECT_TRUE(Contains(rpe.output, "rpe.rot.rmse 0.000000 deg\n")) << rpe.output;
}

// RPE compares the motion over --delta. Poses every 0.1 s from 0 to 3 s (31): the ground truth
// moves along x at 0.5 m/s without turning, the estimate at 0.6 m/s. Over 1 s each estimated
// motion is 0.6 m against 0.5 m: 0.1 m of translational error in every pair and no rotational
// error. A second pair turns in place, the ground truth at 10 deg/s and the estimate at 12 deg/s:
// 2 deg of rotational error in every pair and no translation. Pairs start on poses 0 to 19 (t to
// t + 1 s); the one ending on the last pose is left out, as TUM's evaluate_rpe.py does: 20 pairs.
TEST(Cli, EvalRpeOfAnEstimateWithAKnownMotionError) {
  doaslam::testing::TempDir tmp;
  // x at speed_mps and yaw at deg_per_s from the origin, every 0.1 s from 0 to 3 s
  const auto write = [&](const std::string& name, double speed_mps, double deg_per_s) {
    doaslam::Trajectory poses;
    for (int k = 0; k <= 30; ++k) {
      doaslam::StampedPose p{.t_s = 0.1 * k};
      p.world_from_body.translation() = Eigen::Vector3d(speed_mps * p.t_s, 0.0, 0.0);
      p.world_from_body.linear() =
          Eigen::AngleAxisd(deg_per_s * p.t_s * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
              .toRotationMatrix();
      poses.push_back(p);
    }
    const auto file = tmp.Path() / name;
    doaslam::dataset::WriteTumTrajectory(file, poses);
    return file.string();
  };
  // `eval rpe GT EST` over 1 s prints every line of `expected`
  const auto expect_rpe = [](const std::string& gt, const std::string& est,
                             std::initializer_list<const char*> expected) {
    const CliRun run = Doaslam("eval rpe " + gt + " " + est + " --delta 1 --delta-unit s");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (const char* line : expected) {
      EXPECT_TRUE(Contains(run.output, line)) << line << " in\n" << run.output;
    }
  };
  expect_rpe(write("line_gt.txt", 0.5, 0.0), write("line_est.txt", 0.6, 0.0),
             {"rpe.trans.rmse 0.100000 m\n", "rpe.trans.min 0.100000 m\n",
              "rpe.trans.max 0.100000 m\n", "rpe.rot.rmse 0.000000 deg\n", "rpe.pairs 20\n"});
  expect_rpe(write("spin_gt.txt", 0.0, 10.0), write("spin_est.txt", 0.0, 12.0),
             {"rpe.rot.rmse 2.000000 deg\n", "rpe.rot.min 2.000000 deg\n",
              "rpe.rot.max 2.000000 deg\n", "rpe.trans.rmse 0.000000 m\n", "rpe.pairs 20\n"});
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
  const auto empty = tmp.Write("empty.txt", "# timestamp tx ty tz qx qy qz qw\n");
  for (const std::string command : {"eval ate", "eval rpe"}) {
    const CliRun none = Doaslam(command + " " + gt.string() + " " + empty.string());
    EXPECT_EQ(none.exit_code, 2) << command;
    EXPECT_TRUE(Contains(none.output, "empty.txt: no poses (expected 'timestamp tx ty tz qx qy qz qw' lines)"))
        << command << ": " << none.output;
  }
  const std::string pair = gt.string() + " " + gt.string();
  const std::pair<std::string, std::string> options[] = {
      {"eval ate " + pair + " --offset nan", "--offset: expected a number, got 'nan'"},
      {"eval rpe " + pair + " --offset inf", "--offset: expected a number, got 'inf'"},
      {"eval ate " + pair + " --scale 1e308", "--scale: must be in [1e-06, 1e+06], got 1e308"},
      {"eval rpe " + pair + " --delta 1.5 --delta-unit f",
       "--delta 1.5: a spacing in frames (--delta-unit f) is a whole number >= 1"},
      {"eval rpe " + pair + " --delta 0.5 --delta-unit f", "--delta 0.5: a spacing in frames"}};
  for (const auto& [command, message] : options) {
    const CliRun run = Doaslam(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_TRUE(Contains(run.output, message)) << command << ": " << run.output;
  }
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
  const auto matches = tmp.Path() / "matches.txt";
  const CliRun annotated = Doaslam("eval doa " + gt.string() + " " + est.string() +
                                   " --gate 20 --matches " + matches.string());
  ASSERT_EQ(annotated.exit_code, 0) << annotated.output;
  EXPECT_EQ(doaslam::dataset::ReadTextFile(matches),
            "# timestamp source_id azimuth_deg elevation_deg range_m estimate_deg (gate 20 deg; - "
            "= missed)\n0.008000 1 179.000000 0.000000 2.000000 -179.000000\n"
            "0.016000 1 179.000000 0.000000 2.000000 -\n");
  const CliRun unwritable = Doaslam("eval doa " + gt.string() + " " + est.string() +
                                    " --matches " + (tmp.Path() / "no/such/m.txt").string());
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_TRUE(Contains(unwritable.output, "no/such/m.txt")) << unwritable.output;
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
  const auto silent = tmp.Write("silent/doa_groundtruth.txt", "# timestamp source_id azimuth_deg elevation_deg range_m\n");
  const CliRun no_truth = Doaslam("eval doa " + silent.parent_path().string() + " " + est.string());
  EXPECT_EQ(no_truth.exit_code, 2);
  EXPECT_TRUE(Contains(no_truth.output, "silent/doa_groundtruth.txt: no active source in any frame"))
      << no_truth.output;
}


// Three 64x48 images; object 1 (12x20 px at x = i..i+11) sounds, object 2 (10x10 px at x = 40..49)
// moves silently. The masks cover x < 30 in the first two images; the third has no file and
// masks nothing. Sounding: 480 of 720 px found, 2880 px masked, union 3120. Moving: 480 of 1020,
// union 3420.
TEST(Cli, EvalMaskScoresAFolderOfMasksAndRejectsBadOnes) {
  doaslam::testing::TempDir tmp;
  auto synthetic = doaslam::testing::MakeSyntheticSequence(3, 5);
  std::erase_if(synthetic.doa, [](const doaslam::dataset::DoaLabel& l) { return l.source_id != 1; });
  const auto seq = tmp.Path() / "seq";
  doaslam::testing::WriteSynthetic(synthetic, seq);
  const auto masks = tmp.Path() / "masks";
  std::filesystem::create_directories(masks);
  cv::Mat left = cv::Mat::zeros(48, 64, CV_8UC1);
  left(cv::Rect(0, 0, 30, 48)).setTo(255);
  for (const char* name : {"1000.000000.png", "1000.033333.png"}) doaslam::dataset::WritePng(masks / name, left);

  const CliRun run = Doaslam("eval mask " + seq.string() + " " + masks.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* line : {"mask.images 3\n", "mask.missing 1\n", "mask.sounding.precision 0.1667\n",
                           "mask.sounding.recall 0.6667\n", "mask.sounding.iou 0.1538\n",
                           "mask.moving.precision 0.1667\n", "mask.moving.recall 0.4706\n",
                           "mask.moving.iou 0.1404\n"}) {
    EXPECT_TRUE(Contains(run.output, line)) << line << " in\n" << run.output;
  }
  const CliRun json = Doaslam("eval mask " + seq.string() + " " + masks.string() + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_TRUE(Contains(json.output, "\"truth_px\": 720")) << json.output;

  // a folder holding one mask file (or none), scored against the sequence
  const auto score_folder = [&](const std::string& folder, const char* name, const cv::Mat& image) {
    const auto dir = tmp.Path() / folder;
    std::filesystem::create_directories(dir);
    if (name) doaslam::dataset::WritePng(dir / name, image);
    return Doaslam("eval mask " + seq.string() + " " + dir.string());
  };
  // nothing masked at all: precision is undefined, never NaN
  const CliRun none = score_folder("blank", "1000.000000.png", cv::Mat::zeros(48, 64, CV_8UC1));
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_TRUE(Contains(none.output, "mask.sounding.precision n/a\n")) << none.output;
  EXPECT_TRUE(Contains(none.output, "mask.sounding.recall 0.0000\n")) << none.output;
  EXPECT_FALSE(Contains(none.output, "nan")) << none.output;

  const CliRun wrong_size = score_folder("small", "1000.033333.png", cv::Mat::zeros(48, 32, CV_8UC1));
  EXPECT_EQ(wrong_size.exit_code, 2);
  EXPECT_TRUE(Contains(wrong_size.output, "1000.033333.png': 32x48 pixels, the sequence's images are 64x48"))
      << wrong_size.output;
  const CliRun wrong_type = score_folder("deep", "1000.000000.png", cv::Mat::zeros(48, 64, CV_16UC1));
  EXPECT_EQ(wrong_type.exit_code, 2);
  EXPECT_TRUE(Contains(wrong_type.output, "expected an 8-bit single-channel PNG, got 1 channel(s) of 16 bit"))
      << wrong_type.output;
  const CliRun no_files = score_folder("empty", nullptr, {});
  EXPECT_EQ(no_files.exit_code, 2);
  EXPECT_TRUE(Contains(no_files.output, "has no mask for any image of")) << no_files.output;
  EXPECT_TRUE(Contains(no_files.output, "e.g. 1000.000000.png")) << no_files.output;
  const CliRun not_folder = Doaslam("eval mask " + seq.string() + " " + (masks / "1000.000000.png").string());
  EXPECT_EQ(not_folder.exit_code, 2);
  EXPECT_TRUE(Contains(not_folder.output, "1000.000000.png' is not a folder")) << not_folder.output;
  const CliRun no_truth = Doaslam("eval mask " + kTumSlice.string() + " " + masks.string());
  EXPECT_EQ(no_truth.exit_code, 2);
  EXPECT_TRUE(Contains(no_truth.output, "has no ground-truth masks (mask.txt)")) << no_truth.output;

  // instance masks stamped 5 s after the images: no image has one to be scored against
  const auto shifted = tmp.Path() / "shifted";
  std::filesystem::copy(seq, shifted, std::filesystem::copy_options::recursive);
  std::string list;
  for (int i = 0; i < 3; ++i) {
    char line[96];
    std::snprintf(line, sizeof(line), "%.6f mask/%.6f.png\n", 1005.0 + i / 30.0, 1000.0 + i / 30.0);
    list += line;
  }
  tmp.Write("shifted/mask.txt", list);
  const CliRun unmatched = Doaslam("eval mask " + shifted.string() + " " + masks.string());
  EXPECT_EQ(unmatched.exit_code, 2);
  EXPECT_TRUE(Contains(unmatched.output, "has a ground-truth mask within 1 ms of it")) << unmatched.output;
}

// Every output file is checked before anything is computed: a --stats path in a missing folder
// leaves no trajectory behind, and a folder given as a file is named as such (not as a failed
// rename of a temporary file).
TEST(Cli, OutputFilesThatCannotBeWrittenAreRefusedFirst) {
  doaslam::testing::TempDir tmp;
  const auto missing = tmp.Path() / "none" / "out.csv";
  const auto folder = tmp.Path() / "folder";
  std::filesystem::create_directories(folder);
  const std::string slice = kTumSlice.string(), traj = (tmp.Path() / "t.txt").string();
  const std::string in_missing =
      ": the folder '" + missing.parent_path().string() + "' does not exist";
  const std::string is_folder = folder.string() + ": it is a folder, not a file";
  const std::pair<std::string, std::string> refused[] = {
      {"run " + slice + " --method vo -o " + traj + " --stats " + missing.string(),
       "--stats " + missing.string() + in_missing},
      {"run " + slice + " --method vo -o " + folder.string(), "-o " + is_folder},
      {"doa " + slice + " -o " + traj + " --weights " + folder.string(), "--weights " + is_folder},
      {"eval doa " + slice + " " + slice + "/groundtruth.txt --matches " + missing.string(),
       "--matches " + missing.string() + in_missing},
      {"rir --room 6,5,3 --source 2,2,1.5 --mics 3,3,1.5 --t60 0.3 -o " + folder.string(),
       "-o " + is_folder},
      {"bench --seq " + slice + " -o " + missing.string(), "-o " + missing.string() + in_missing},
  };
  for (const auto& [command, message] : refused) {
    const CliRun run = Doaslam(command);
    EXPECT_EQ(run.exit_code, 2) << command << "\n" << run.output;
    EXPECT_TRUE(Contains(run.output, message)) << command << "\n" << run.output;
  }
  EXPECT_FALSE(std::filesystem::exists(traj));
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

}  // namespace
