// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The fusion's claims on simulated sequences (issue 7): short runs of built-in scenarios, rendered
// and synthesised inside the test, then `vo`, `doaslam` and `doaslam+depth` through the runner of
// `doaslam run`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/scenario.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/eval/mask_metrics.hpp"
#include "doaslam/eval/trajectory_error.hpp"
#include "doaslam/sim/sequence_generator.hpp"
#include "method_runner.hpp"
#include "support/csv_cells.hpp"
#include "support/temp_dir.hpp"

namespace doaslam {
namespace {

using testing::TempDir;

// one whole pass of the AGV across the view (mo1) or along it (mo3), at the suite's 640x480: at
// 320x240 doaslam loses about half of mo1's frames and the ATE says little
constexpr double kDuration_s = 10.0;
constexpr int kWidth_px = 640, kHeight_px = 480;

struct Runs {
  apps::RunOutput vo;
  apps::RunOutput doaslam;
  apps::RunOutput doaslam_depth;
  std::optional<apps::RunOutput> doaslam_confirmed;  // with RunScenario(..., confirmed = true)
  Trajectory groundtruth;
};

// the built-in scenario `name`, simulated at `duration_s` and width x height into `dir`
dataset::Sequence Simulate(const TempDir& dir, const std::string& name, double duration_s,
                           int width = kWidth_px, int height = kHeight_px) {
  dataset::Scenario scenario = dataset::BuiltinScenario(name);
  scenario.duration_s = duration_s;
  scenario.camera.width = width;
  scenario.camera.height = height;
  dataset::ValidateScenario(scenario);
  sim::GenerateSequence(scenario, dir.Path() / name, {.num_threads = 2});
  return dataset::Sequence::Open(dir.Path() / name);
}

// simulates the scenario at `duration_s` and the test's size, then runs the three methods on it,
// and doaslam+confirmed when asked
Runs RunScenario(const std::string& name, double duration_s = kDuration_s, bool confirmed = false) {
  TempDir dir;
  const auto seq = Simulate(dir, name, duration_s);
  Runs runs{.vo = apps::RunOnSequence(seq, {.method = ParseMethod("vo")}),
            .doaslam = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam")}),
            .doaslam_depth = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam+depth")}),
            .groundtruth = *seq.GroundTruth()};
  if (confirmed) {
    runs.doaslam_confirmed = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam+confirmed")});
  }
  return runs;
}

double Ate_m(const Runs& runs, const apps::RunOutput& out) {
  return eval::ComputeAte(runs.groundtruth, out.trajectory).translation_m.rmse;
}

double InlierShareOnMoving(const apps::RunOutput& out) {
  return static_cast<double>(out.inliers_on_moving) / static_cast<double>(out.inliers_counted);
}

class SimulatedFusionTest : public ::testing::TestWithParam<std::string> {};

// The claims of issue 7 on one simulation (ctest runs every case in its own process):
// - the zones cover >= 80 % of the pixels of sounding robots (summed over the images);
// - the share of VO inlier features on moving objects with doaslam is <= 1/4 of vo's;
// - doaslam's ATE is below vo's, and doaslam+depth's at most a third of it (the paper's headline
//   ratio).
TEST_P(SimulatedFusionTest, ZonesCoverSoundingRobotsAndCutTheirInliersToAQuarter) {
  const Runs runs = RunScenario(GetParam());
  ASSERT_TRUE(runs.doaslam.zones.has_value());
  ASSERT_TRUE(runs.doaslam.zones->Recall()) << "no sounding robot in view";
  EXPECT_GE(*runs.doaslam.zones->Recall(), 0.80)
      << "precision " << runs.doaslam.zones->Precision().value_or(0.0);

  ASSERT_GT(runs.vo.inliers_counted, 0u);
  ASSERT_GT(runs.doaslam.inliers_counted, 0u);
  const double vo_share = InlierShareOnMoving(runs.vo);
  const double doaslam_share = InlierShareOnMoving(runs.doaslam);
  // the claim is only meaningful when the robots do reach plain VO's inliers
  ASSERT_GT(vo_share, 0.02) << "the robots hardly reach vo's inliers";
  EXPECT_LE(doaslam_share, 0.25 * vo_share) << "vo " << vo_share << ", doaslam " << doaslam_share;

  // the robot drags plain VO; the depth-refined zones remove it and keep the background
  const double vo_ate_m = Ate_m(runs, runs.vo), doaslam_ate_m = Ate_m(runs, runs.doaslam);
  const double depth_ate_m = Ate_m(runs, runs.doaslam_depth);
  std::printf("ATE RMSE: vo %.4f m, doaslam %.4f m, doaslam+depth %.4f m\n", vo_ate_m, doaslam_ate_m,
              depth_ate_m);
  EXPECT_LT(doaslam_ate_m, vo_ate_m);
  EXPECT_LE(depth_ate_m, vo_ate_m / 3.0);
}

// sp4: a static observer among five driving Spark-Ts, all sounding at once. Over these 10 s the
// robots hardly drag plain VO (0.0011 m): its first keyframe's map holds the whole background. The
// full-height bands of doaslam take most of that background away with the robots (0.0077 m, and a
// larger share of its inliers on robots than vo's); the zones cut to the robots' depth segments,
// and the bands' background kept for matching to confirmed map points, do not (0.0001 and
// 0.0003 m). The localiser hears about one robot per frame here (zone recall ~60 %: the >= 80 %
// claim is tested on mo1/mo3).
TEST(SimulatedFusion, AmongFiveRobotsZonesThatKeepTheBackgroundBeatFullHeightBands) {
  const Runs runs = RunScenario("sp4", kDuration_s, true);
  const double vo_ate_m = Ate_m(runs, runs.vo), doaslam_ate_m = Ate_m(runs, runs.doaslam);
  const double depth_ate_m = Ate_m(runs, runs.doaslam_depth);
  const double confirmed_ate_m = Ate_m(runs, *runs.doaslam_confirmed);
  std::printf("sp4 ATE RMSE: vo %.4f m, doaslam %.4f m, doaslam+depth %.4f m, doaslam+confirmed "
              "%.4f m\n", vo_ate_m, doaslam_ate_m, depth_ate_m, confirmed_ate_m);
  EXPECT_LT(depth_ate_m, vo_ate_m);
  EXPECT_LE(depth_ate_m, doaslam_ate_m / 3.0);
  EXPECT_LT(InlierShareOnMoving(runs.doaslam_depth), InlierShareOnMoving(runs.doaslam));
  // the background the bands cover still constrains the pose where the map confirmed it
  EXPECT_LE(confirmed_ate_m, doaslam_ate_m / 3.0);
  EXPECT_GT(runs.doaslam_confirmed->inliers_counted, runs.doaslam.inliers_counted);
}

// mo4 at full length: from 12.5 s on the AGV passes so close under the camera that only its top
// is in view. Its surface must be found on the top (above the floor plane), not on the wall beyond
// it, or the depth-refined zone masks the wall and leaves the robot (ATE 0.32 m against vo's 0.46 m
// before the floor plane).
TEST(SimulatedFusion, DepthRefinedZonesTakeARobotSeenFromAbove) {
  const Runs runs = RunScenario("mo4", 20.0);
  const double vo_ate_m = Ate_m(runs, runs.vo), doaslam_ate_m = Ate_m(runs, runs.doaslam);
  const double depth_ate_m = Ate_m(runs, runs.doaslam_depth);
  std::printf("mo4 ATE RMSE: vo %.4f m, doaslam %.4f m, doaslam+depth %.4f m\n", vo_ate_m,
              doaslam_ate_m, depth_ate_m);
  EXPECT_LT(doaslam_ate_m, vo_ate_m);
  EXPECT_LE(depth_ate_m, vo_ate_m / 3.0);
}

// DOA methods start the odometry 0.8 s after the first audio sample: the images before have no
// pose in the trajectory, whether the DOA is computed on the audio or read back from doa.txt.
TEST(SimulatedFusion, DoaMethodsHaveNoPoseBeforeTheLocalisersWarmUp) {
  TempDir dir;
  const auto seq = Simulate(dir, "mo3", 2.0, 320, 240);
  ASSERT_TRUE(seq.AudioStart().has_value());
  const double start_s = seq.AudioStart()->t_first_sample_s + PipelineOptions{}.doa_warmup_s;
  const auto vo = apps::RunOnSequence(seq, {.method = ParseMethod("vo")});
  const auto doaslam = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam")});
  const auto replayed = apps::RunOnSequence(
      seq, {.method = ParseMethod("doaslam"), .doa = apps::DoaFramesFromEstimates(doaslam.doa)});
  EXPECT_EQ(vo.trajectory.size(), seq.Frames().size());
  for (const auto* out : {&doaslam, &replayed}) {
    ASSERT_EQ(out->frames.size(), seq.Frames().size());
    ASSERT_FALSE(out->trajectory.empty());
    EXPECT_GE(out->trajectory.front().t_s, start_s - 1e-9);
    std::size_t before = 0;
    for (const auto& f : out->frames) before += f.t_s < start_s - 1e-9;
    EXPECT_GT(before, 0u);
    EXPECT_EQ(out->trajectory.size(), seq.Frames().size() - before);
    for (std::size_t k = 0; k < before; ++k) {
      EXPECT_EQ(out->frames[k].state, vo::TrackingState::kNotInitialised);
    }
    EXPECT_EQ(out->frames[before].state, vo::TrackingState::kTracked);
  }
}

TEST(SoundingSourceRadius, IsHalfTheDiagonalOfTheWidestSoundingFootprint) {
  const dataset::ObjectInfo spark{.id = 1, .kind = "spark-t", .size_m = {0.34, 0.28, 0.36}, .emits_sound = true};
  dataset::ObjectInfo agv{.id = 2, .kind = "agv", .size_m = {0.9, 0.6, 0.4}, .emits_sound = false};
  EXPECT_NEAR(*apps::SoundingSourceRadius_m({spark, agv}), 0.5 * std::hypot(0.34, 0.28), 1e-12);
  agv.emits_sound = true;
  EXPECT_NEAR(*apps::SoundingSourceRadius_m({spark, agv}), 0.5 * std::hypot(0.9, 0.6), 1e-12);
  agv.size_m.setZero();  // a sounding object without a size says nothing of its width
  EXPECT_NEAR(*apps::SoundingSourceRadius_m({agv, spark}), 0.5 * std::hypot(0.34, 0.28), 1e-12);
  EXPECT_FALSE(apps::SoundingSourceRadius_m({agv}).has_value());
  EXPECT_FALSE(apps::SoundingSourceRadius_m({}).has_value());
}

// Zones are scored against the robots heard at each image's time (doa_groundtruth.txt): sp1's
// spark5 is parked at the right edge of the view for the whole sequence and makes no motor noise,
// so its pixels are not "sounding" although objects.yaml gives it a noise source.
TEST(SimulatedFusion, ZonesAreScoredAgainstTheRobotsHeardAtTheImagesTime) {
  TempDir dir;
  const auto seq = Simulate(dir, "sp1", 2.0, 320, 240);
  ASSERT_TRUE(seq.DoaGroundTruth().has_value());
  for (const auto& label : *seq.DoaGroundTruth()) ASSERT_NE(label.source_id, 5) << "spark5 is silent";
  const auto out = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam")});
  ASSERT_EQ(out.truth.size(), seq.Frames().size());
  std::size_t parked_px = 0;
  for (std::size_t k = 0; k < out.truth.size(); ++k) {
    ASSERT_TRUE(out.truth[k] && out.truth[k]->zones) << "image " << k;
    const double t_s = seq.Frames()[k].rgb_t_s;
    const cv::Mat ids = seq.LoadMaskNear(t_s);
    const std::set<int> heard = dataset::ActiveSourcesAt(*seq.DoaGroundTruth(), t_s, 0.5 / 30.0);
    std::size_t heard_px = 0;
    for (auto it = ids.begin<std::uint16_t>(); it != ids.end<std::uint16_t>(); ++it) {
      heard_px += heard.contains(*it);
      parked_px += *it == 5;
    }
    EXPECT_EQ(out.truth[k]->zones->truth_px, heard_px) << "image " << k;
  }
  EXPECT_GT(parked_px, 0u) << "spark5 is in view";
}

// sp1's spark5 stands at the same pose for the whole sequence: static scene to the odometry, so
// vo+oracle keeps its pixels and the inlier share leaves it out, while the other robots count.
TEST(SimulatedFusion, AParkedRobotIsStaticSceneForTheOracleAndTheInlierShare) {
  TempDir dir;
  const auto seq = Simulate(dir, "sp1", 2.0, 320, 240);
  ASSERT_EQ(eval::StaticObjectIds(seq.ObjectTrajectories()), (std::set<int>{5}));
  const auto masks_dir = dir.Path() / "oracle_masks";
  const auto oracle = apps::RunOnSequence(seq, {.method = ParseMethod("vo+oracle"), .masks_dir = masks_dir.string()});
  const auto vo = apps::RunOnSequence(seq, {.method = ParseMethod("vo")});
  ASSERT_EQ(vo.frames.size(), seq.Frames().size());
  std::size_t parked_px = 0, moving_px = 0, on_parked = 0, on_moving = 0;
  for (std::size_t k = 0; k < seq.Frames().size(); ++k) {
    const double t_s = seq.Frames()[k].rgb_t_s;
    const cv::Mat ids = seq.LoadMaskNear(t_s);
    char name[64];
    std::snprintf(name, sizeof(name), "%.6f.png", t_s);
    const cv::Mat mask = cv::imread((masks_dir / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(mask.size(), ids.size()) << name;
    const cv::Mat parked = ids == 5, moving = (ids != 0) & (ids != 5);
    parked_px += static_cast<std::size_t>(cv::countNonZero(parked));
    moving_px += static_cast<std::size_t>(cv::countNonZero(moving));
    EXPECT_EQ(cv::countNonZero(mask & parked), 0) << name;
    EXPECT_EQ(cv::countNonZero(mask & moving), cv::countNonZero(moving)) << name;
    std::size_t frame_on_moving = 0;
    for (const auto& p : vo.frames[k].inlier_px) {
      const auto id = ids.at<std::uint16_t>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
      on_parked += id == 5;
      frame_on_moving += id != 0 && id != 5;
    }
    ASSERT_TRUE(vo.truth[k].has_value());
    EXPECT_EQ(vo.truth[k]->inliers_on_moving, frame_on_moving) << "image " << k;
    on_moving += frame_on_moving;
  }
  EXPECT_GT(parked_px, 0u) << "spark5 is in view";
  EXPECT_GT(moving_px, 0u);
  EXPECT_GT(on_parked, 0u) << "vo tracks features on the parked robot";
  EXPECT_EQ(vo.inliers_on_moving, on_moving);
}

// doaslam sizes its zones for the sequence's robots (objects.yaml) unless told otherwise: on mo1
// the AGV (0.9 x 0.6 m) gets wider zones than a 0.2 m source would, and they cover more of it.
TEST(SimulatedFusion, ZonesAreSizedForTheSequencesRobots) {
  TempDir dir;
  const auto seq = Simulate(dir, "mo1", 4.0, 320, 240);
  const auto agv = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam")});
  const auto small = apps::RunOnSequence(seq, {.method = ParseMethod("doaslam"), .source_radius_m = 0.2});
  ASSERT_TRUE(agv.source_radius && small.source_radius);
  EXPECT_NEAR(agv.source_radius->radius_m, 0.5 * std::hypot(0.9, 0.6), 1e-9);
  EXPECT_EQ(agv.source_radius->origin, "objects.yaml: agv");
  EXPECT_EQ(small.source_radius->radius_m, 0.2);
  EXPECT_EQ(small.source_radius->origin, "--source-radius");
  ASSERT_TRUE(agv.zones && small.zones && agv.zones->Recall() && small.zones->Recall());
  EXPECT_GT(agv.zones->predicted_px, small.zones->predicted_px);
  EXPECT_GT(*agv.zones->Recall(), *small.zones->Recall());
  // the per-frame statistics carry the same counts, frame by frame
  std::istringstream csv(apps::FrameStatsCsv(agv));
  std::string line;
  std::getline(csv, line);
  ASSERT_TRUE(
      line.ends_with(",sounding_px,sounding_px_masked,dropped,mask_lifted,too_fast"))
      << line;
  std::size_t on_moving = 0, sounding_px = 0, masked_px = 0, rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const std::vector<std::string> cells = testing::CsvCells(line);
    ASSERT_EQ(cells.size(), 20u) << line;
    EXPECT_EQ(cells[17], "0") << "no image is dropped outside --realtime";
    EXPECT_TRUE(cells[18] == "0" || cells[18] == "1") << line;
    EXPECT_TRUE(cells[19] == "0" || (cells[19] == "1" && cells[2] == "lost")) << line;
    on_moving += std::stoul(cells[14]);
    if (cells[15].empty()) continue;  // no zones for this image
    sounding_px += std::stoul(cells[15]);
    masked_px += std::stoul(cells[16]);
  }
  EXPECT_EQ(rows, agv.frames.size());
  EXPECT_EQ(on_moving, agv.inliers_on_moving);
  EXPECT_EQ(sounding_px, agv.zones->truth_px);
  EXPECT_EQ(masked_px, agv.zones->intersection_px);
  // the methods without adaptive zones do not use it
  EXPECT_FALSE(apps::RunOnSequence(seq, {.method = ParseMethod("vo+doa")}).source_radius.has_value());
}

// The sp scenarios are left out: their five Spark-T robots sound at once and the localiser finds
// one or two of them per frame, so the zones cannot reach 80 % of the sounding pixels there (sp4,
// 10 s at 320x240: 56 % recall, doaslam's inlier share on moving objects 0.47 of vo's).
INSTANTIATE_TEST_SUITE_P(Builtin, SimulatedFusionTest, ::testing::Values("mo1", "mo3"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace doaslam
