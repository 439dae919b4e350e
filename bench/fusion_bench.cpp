// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The per-image cost of turning DOA frames into an exclusion mask: a 640 x 480 depth image of a
// robot-sized box on the floor in front of a wall, four DOA frames (125 Hz against 30 Hz) with a
// peak on the box. Arg 0: doaslam (range-aware full-height bands); 1: doaslam+depth. And the
// runner's scoring of each image's mask against the instance mask (doaslam run, leaderboard).
#include <numbers>

#include <benchmark/benchmark.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/eval/mask_metrics.hpp"
#include "doaslam/fusion/zone_masker.hpp"
#include "support/box_scene.hpp"

namespace {

using namespace doaslam;

void BM_ZoneMasker(benchmark::State& state) {
  const PinholeCamera cam = test::BoxScene::Camera();
  const cv::Mat depth = test::BoxScene{.pitch_deg = 5.0, .box_depth_m = 1.5}.Render();
  Eigen::VectorXd grid(72);
  for (int i = 0; i < 72; ++i) grid(i) = (-180.0 + 5.0 * (i + 1)) * std::numbers::pi / 180.0;
  ZoneMaskerOptions options;
  options.depth_refined = state.range(0) == 1;
  const ZoneMasker masker(AzimuthProjector(cam, AzureKinectCamFromArray()), grid, options);
  DoaFrame frame{.weights = Eigen::VectorXf::Constant(72, 0.001f)};
  frame.weights(35) = 1.0f;
  frame.peaks.push_back({grid(35), 1.0});
  const std::vector<const DoaFrame*> frames(4, &frame);
  for (auto _ : state) benchmark::DoNotOptimize(masker.Compute(frames, depth).mask.data);
  state.SetLabel(options.depth_refined ? "doaslam+depth" : "doaslam");
}
BENCHMARK(BM_ZoneMasker)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// a 640 x 480 band mask against instance ids with two robots, one of them sounding
void BM_MaskScores(benchmark::State& state) {
  cv::Mat predicted(480, 640, CV_8UC1, cv::Scalar(0));
  predicted.colRange(200, 420).setTo(255);
  cv::Mat ids(480, 640, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(250, 200, 150, 120)).setTo(3);
  ids(cv::Rect(500, 220, 80, 90)).setTo(4);
  const std::set<int> sounding = {3};
  for (auto _ : state) {
    eval::MaskScores scores;
    scores.Add(predicted, ids, sounding);
    benchmark::DoNotOptimize(scores.intersection_px);
  }
}
BENCHMARK(BM_MaskScores)->Unit(benchmark::kMicrosecond);

}  // namespace
