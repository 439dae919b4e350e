// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Closed loop on a rendered static scene: a known camera path in, ATE out; plus the exclusion
// mask and determinism checks on the same scene.
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/eval/trajectory_error.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"
#include "support/expect_error.hpp"
#include "support/textured_room.hpp"

namespace doaslam::vo {
namespace {

constexpr int kFrames = 60;

struct VoRun {
  Trajectory truth;
  Trajectory estimate;
  std::vector<FrameResult> results;
};

// renders the path once per process; frames are shared by the tests below
const std::vector<test::RgbdImage>& Frames() {
  static const std::vector<test::RgbdImage> frames = [] {
    const PinholeCamera cam;
    const test::TexturedRoom room;
    std::vector<test::RgbdImage> out;
    for (int k = 0; k < kFrames; ++k) out.push_back(room.Render(cam, test::SyntheticPath(k)));
    return out;
  }();
  return frames;
}

// `mask_of_frame(k)` is frame k's exclusion mask
template <typename MaskOfFrame>
VoRun RunVoMasked(MaskOfFrame mask_of_frame, const RgbdOdometryOptions& options = {}) {
  cv::setNumThreads(1);
  RgbdOdometry vo(PinholeCamera{}, options);
  VoRun run;
  for (int k = 0; k < kFrames; ++k) {
    const double t_s = k / 30.0;
    const auto& img = Frames()[static_cast<std::size_t>(k)];
    const FrameResult r = vo.Track(img.gray, img.depth_m, t_s, mask_of_frame(k));
    run.truth.push_back({t_s, test::SyntheticPath(k)});
    run.estimate.push_back({t_s, r.world_from_cam});
    run.results.push_back(r);
  }
  return run;
}

VoRun RunVo(const cv::Mat& exclusion_mask = cv::Mat(), const RgbdOdometryOptions& options = {}) {
  return RunVoMasked([&](int) { return exclusion_mask; }, options);
}

TEST(SyntheticSceneVo, AteBelowOneCentimetreWithoutLostFrames) {
  const VoRun run = RunVo();
  for (const auto& r : run.results) EXPECT_NE(r.state, TrackingState::kLost) << r.t_s;
  const eval::AteResult ate = eval::ComputeAte(run.truth, run.estimate);
  std::printf("synthetic room: ATE RMSE %.5f m over %d frames\n", ate.translation_m.rmse, kFrames);
  EXPECT_LE(ate.translation_m.rmse, 0.01);
}

TEST(SyntheticSceneVo, WithLocalBaStillBelowOneCentimetre) {
  const VoRun run = RunVo(cv::Mat(), RgbdOdometryOptions{.local_ba = true});
  int keyframes = 0;
  for (const auto& r : run.results) {
    EXPECT_NE(r.state, TrackingState::kLost) << r.t_s;
    keyframes += r.stats.keyframe ? 1 : 0;
  }
  EXPECT_GE(keyframes, 3);
  const eval::AteResult ate = eval::ComputeAte(run.truth, run.estimate);
  std::printf("synthetic room with local BA: ATE RMSE %.5f m\n", ate.translation_m.rmse);
  EXPECT_LE(ate.translation_m.rmse, 0.01);
}

TEST(SyntheticSceneVo, TracksWithAnExclusionMaskAndKeepsNoFeatureInIt) {
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(220, 140, 200, 200), cv::Scalar(255), cv::FILLED);
  const VoRun run = RunVo(mask);
  const eval::AteResult ate = eval::ComputeAte(run.truth, run.estimate);
  EXPECT_LE(ate.translation_m.rmse, 0.015);
  // the odometry's own features: no inlier of any frame lies in the mask
  std::size_t inliers = 0;
  for (const auto& r : run.results) {
    for (const auto& px : r.inlier_px) {
      EXPECT_EQ(mask.at<uchar>(cvRound(px.y), cvRound(px.x)), 0) << "t = " << r.t_s << " s: " << px;
      ++inliers;
    }
  }
  EXPECT_GT(inliers, 100u * kFrames);
}

// A full-height band over the left 75 % of the first image (the cap of doaslam's bands) leaves the
// extractor a quarter of the view: the features needed to initialise shrink with it, so the world
// frame is the first image and tracking holds; an odometry asking for more than the band leaves
// does not start.
TEST(SyntheticSceneVo, InitialisesOnTheFirstImageBehindAWideMask) {
  cv::Mat band(480, 640, CV_8UC1, cv::Scalar(0));
  band.colRange(0, 480).setTo(255);
  const RgbdOdometryOptions options{.min_init_features = 1000};
  const auto& first = Frames()[0];
  const OrbFeatures f = OrbExtractor(options.orb).Extract(first.gray, band);
  std::printf("features outside the band: %zu of %d\n", f.keypoints.size(), options.orb.num_features);
  ASSERT_LT(f.keypoints.size(), 1000u) << "the band must leave fewer than min_init_features";
  const VoRun run = RunVo(band, options);
  EXPECT_EQ(run.results.front().state, TrackingState::kTracked);
  EXPECT_TRUE(run.results.front().stats.keyframe);
  for (const auto& r : run.results) EXPECT_NE(r.state, TrackingState::kLost) << r.t_s;
  EXPECT_LE(eval::ComputeAte(run.truth, run.estimate).translation_m.rmse, 0.015);
  const VoRun strict = RunVoMasked([&](int) { return band; }, RgbdOdometryOptions{.min_init_features = 8 * 1000});
  EXPECT_EQ(strict.results.front().state, TrackingState::kNotInitialised);
}

// A band over the left 75 % of the view appears after 20 frames that saw everything. Dropping
// its keypoints leaves a quarter of the view; with MaskedKeypoints::kFlag the keypoints inside
// still match the points two keyframes confirmed, so the static scene behind the band keeps
// constraining the pose (ALGORITHMS.md §6.7).
TEST(SyntheticSceneVo, ConfirmedPointsInsideABandStillConstrainThePose) {
  cv::Mat band(480, 640, CV_8UC1, cv::Scalar(0));
  band.colRange(0, 480).setTo(255);
  const cv::Mat none;
  const auto mask_of_frame = [&](int k) { return k < 20 ? none : band; };
  const VoRun drop = RunVoMasked(mask_of_frame);
  const VoRun flag =
      RunVoMasked(mask_of_frame, RgbdOdometryOptions{.masked_keypoints = MaskedKeypoints::kFlag});
  const auto inliers_after_20 = [&](const VoRun& run, bool in_band) {
    std::size_t n = 0;
    for (std::size_t k = 20; k < run.results.size(); ++k) {
      for (const auto& px : run.results[k].inlier_px) {
        n += (band.at<uchar>(cvRound(px.y), cvRound(px.x)) != 0) == in_band ? 1 : 0;
      }
    }
    return n;
  };
  const double drop_ate_m = eval::ComputeAte(drop.truth, drop.estimate).translation_m.rmse;
  const double flag_ate_m = eval::ComputeAte(flag.truth, flag.estimate).translation_m.rmse;
  std::printf("band after 20 frames: inliers in it %zu (drop %zu), outside %zu (drop %zu); ATE "
              "RMSE %.5f m (drop %.5f m)\n", inliers_after_20(flag, true),
              inliers_after_20(drop, true), inliers_after_20(flag, false),
              inliers_after_20(drop, false), flag_ate_m, drop_ate_m);
  EXPECT_EQ(inliers_after_20(drop, true), 0u);
  // 6672 in the band against 11175 outside (2026-12-20)
  EXPECT_GT(static_cast<double>(inliers_after_20(flag, true)),
            0.4 * static_cast<double>(inliers_after_20(flag, false)));
  for (const auto& r : flag.results) EXPECT_NE(r.state, TrackingState::kLost) << r.t_s;
  EXPECT_LE(flag_ate_m, 0.01);
  EXPECT_LT(flag_ate_m, drop_ate_m);  // 0.0036 against 0.0051 m
}

// A sound zone that jumps from one robot to another leaves the odometry a different part of the
// view from one frame to the next: after 10 frames that see everything, the exclusion mask swaps
// every 15 frames between the left and the right 60 % of the image, so the new frame shares no
// feature with the last frame or the last keyframe; relocalising against the whole local map finds
// the part seen earlier (the last keyframe alone: 20 frames lost, ATE 3.4 cm).
TEST(SyntheticSceneVo, RelocalisesWhenTheMaskSwapsToAPartSeenEarlier) {
  cv::Mat see_right(480, 640, CV_8UC1, cv::Scalar(0));
  see_right.colRange(0, 384).setTo(255);
  cv::Mat see_left(480, 640, CV_8UC1, cv::Scalar(0));
  see_left.colRange(256, 640).setTo(255);
  const cv::Mat see_all;
  const VoRun run = RunVoMasked([&](int k) {
    if (k < 10) return see_all;
    return (k - 10) / 15 % 2 == 0 ? see_right : see_left;
  });
  int lost = 0;
  for (const auto& r : run.results) lost += r.state == TrackingState::kLost ? 1 : 0;
  const eval::AteResult ate = eval::ComputeAte(run.truth, run.estimate);
  std::printf("synthetic room, mask swapping halves: %d lost, ATE RMSE %.5f m\n", lost,
              ate.translation_m.rmse);
  EXPECT_LE(lost, 3);
  EXPECT_LE(ate.translation_m.rmse, 0.015);
}

// A zone that jumps across the image between the first two images: keyframe 0 is made behind a
// band over the right half, every later image behind one over the left 60 %, so no point of the
// map projects onto a free pixel of image 1. That image keeps its masked keypoints and tracks
// with them (FrameStats::mask_lifted, ALGORITHMS.md §6.3) until a keyframe has put points in the
// free columns; without it the odometry has nothing to match and stays lost.
TEST(SyntheticSceneVo, AMaskThatHidesTheWholeMapIsLiftedUntilTheMapReachesTheFreeColumns) {
  cv::Mat see_left(480, 640, CV_8UC1, cv::Scalar(0));
  see_left.colRange(320, 640).setTo(255);
  cv::Mat see_right(480, 640, CV_8UC1, cv::Scalar(0));
  see_right.colRange(0, 384).setTo(255);
  const auto mask_of_frame = [&](int k) { return k == 0 ? see_left : see_right; };
  const VoRun lifted = RunVoMasked(mask_of_frame);
  const VoRun never = RunVoMasked(mask_of_frame, RgbdOdometryOptions{.min_free_map_points = 0});
  const auto count = [](const VoRun& run, auto pred) {
    int n = 0;
    for (const auto& r : run.results) n += pred(r) ? 1 : 0;
    return n;
  };
  const auto is_lost = [](const FrameResult& r) { return r.state == TrackingState::kLost; };
  const auto is_lifted = [](const FrameResult& r) { return r.stats.mask_lifted; };
  const double ate_m = eval::ComputeAte(lifted.truth, lifted.estimate).translation_m.rmse;
  std::printf("mask jumping after keyframe 0: lifted in %d images, %d lost, ATE RMSE %.5f m; "
              "never lifted: %d lost\n", count(lifted, is_lifted), count(lifted, is_lost), ate_m,
              count(never, is_lost));
  EXPECT_FALSE(lifted.results[0].stats.mask_lifted);  // keyframe 0 has no map to hide
  EXPECT_TRUE(lifted.results[1].stats.mask_lifted);
  EXPECT_LE(count(lifted, is_lifted), 3);
  EXPECT_EQ(count(lifted, is_lost), 0);
  EXPECT_LE(ate_m, 0.015);
  EXPECT_EQ(count(never, is_lifted), 0);
  EXPECT_GT(count(never, is_lost), kFrames / 2);
}

// The camera jumps from its pose of frame 10 to that of frame 59 (0.39 m) in one image interval
// and then stands still there: no camera moves 12 m/s, so the pose found is refused
// (FrameStats::too_fast, lost) until the time since the last tracked pose allows the distance
// (3 m/s x dt + 0.05 m: 0.15, 0.25, 0.35 and then 0.45 m); then it relocalises at the right pose.
// Without the bound the jump is tracked at once.
TEST(SyntheticSceneVo, APoseFartherThanTheCameraCanMoveIsRefusedUntilTheTimeAllowsIt) {
  constexpr int kLast = 10, kShown = 59, kImages = 20;
  const auto run = [](const RgbdOdometryOptions& options) {
    cv::setNumThreads(1);
    RgbdOdometry vo(PinholeCamera{}, options);
    std::vector<FrameResult> results;
    for (int k = 0; k < kImages; ++k) {
      const auto& img = Frames()[static_cast<std::size_t>(k <= kLast ? k : kShown)];
      results.push_back(vo.Track(img.gray, img.depth_m, k / 30.0));
    }
    return results;
  };
  const Eigen::Vector3d shown_m = test::SyntheticPath(kShown).translation();
  const double jump_m = (shown_m - test::SyntheticPath(kLast).translation()).norm();
  ASSERT_GT(jump_m, 0.36);
  ASSERT_LT(jump_m, 0.40);
  const auto error_m = [&](const FrameResult& r) {
    return (r.world_from_cam.translation() - shown_m).norm();
  };
  const std::vector<FrameResult> bounded = run({});
  for (int k = 0; k < kImages; ++k) {
    const bool refused = k > kLast && k <= kLast + 3;
    EXPECT_EQ(bounded[k].stats.too_fast, refused) << k;
    if (refused) {
      EXPECT_EQ(bounded[k].state, TrackingState::kLost) << k;
    }
  }
  EXPECT_EQ(bounded[kLast + 4].state, TrackingState::kRelocalised);
  for (int k = kLast + 4; k < kImages; ++k) EXPECT_LT(error_m(bounded[k]), 0.01) << k;

  const std::vector<FrameResult> unbounded = run(RgbdOdometryOptions{.max_speed_mps = 0.0});
  EXPECT_NE(unbounded[kLast + 1].state, TrackingState::kLost);
  for (int k = kLast + 1; k < kImages; ++k) EXPECT_LT(error_m(unbounded[k]), 0.01) << k;
  for (const FrameResult& r : unbounded) EXPECT_FALSE(r.stats.too_fast) << r.t_s;
}

TEST(SyntheticSceneVo, BadMasksAndOptionsAreRefused) {
  const auto& img = Frames()[0];
  RgbdOdometry vo(PinholeCamera{});
  doaslam::testing::ExpectErrorContaining<InputError>(
      [&] { vo.Track(img.gray, img.depth_m, 0.0, cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))); },
      {"RgbdOdometry::Track: exclusion mask must be CV_8UC1 of 640x480, got 320x240"});
  doaslam::testing::ExpectErrorContaining<InputError>(
      [&] { vo.Track(img.gray, img.depth_m, 0.0, cv::Mat(480, 640, CV_32F, cv::Scalar(0))); },
      {"exclusion mask must be CV_8UC1", "got 640x480 of OpenCV type 5"});
  doaslam::testing::ExpectErrorContaining<ConfigError>(
      [] { RgbdOdometryOptions{.min_free_map_points = -1}.Validate(); },
      {"RgbdOdometryOptions::min_free_map_points = -1", "violated: min_free_map_points >= 0"});
  doaslam::testing::ExpectErrorContaining<ConfigError>(
      [] { RgbdOdometryOptions{.max_speed_mps = -1.0}.Validate(); },
      {"RgbdOdometryOptions::max_speed_mps = -1", "violated: max_speed_mps >= 0"});
  doaslam::testing::ExpectErrorContaining<ConfigError>(
      [] { RgbdOdometryOptions{.speed_margin_m = -0.5}.Validate(); },
      {"RgbdOdometryOptions::speed_margin_m = -0.5", "violated: speed_margin_m >= 0"});
}

TEST(SyntheticSceneVo, DeterministicForOneThread) {
  const VoRun a = RunVo();
  const VoRun b = RunVo();
  ASSERT_EQ(a.estimate.size(), b.estimate.size());
  for (std::size_t i = 0; i < a.estimate.size(); ++i) {
    EXPECT_TRUE(a.estimate[i].world_from_body.matrix() == b.estimate[i].world_from_body.matrix())
        << "frame " << i;
    EXPECT_EQ(a.results[i].stats.inliers, b.results[i].stats.inliers);
  }
}

}  // namespace
}  // namespace doaslam::vo
