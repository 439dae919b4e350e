// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// VO stages at 640x480 on deterministic synthetic inputs: ORB extraction with 1000 features (and
// behind a band), projection matching, pose-only optimisation, and one full tracked frame; and the
// cost of a frame against the number of features and the image size (BM_Scaling*).
#include <algorithm>
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "doaslam/vo/orb_matcher.hpp"
#include "doaslam/vo/pose_optimizer.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"

namespace doaslam::vo {
namespace {

// a seeded blob texture with a slanted-plane depth, shifted by `shift_px` to the right; the
// blob count grows with the image area so that the texture density stays that of 640x480
struct SyntheticRgbd {
  cv::Mat gray;
  cv::Mat depth_m;
};

SyntheticRgbd MakeInput(double shift_px, int width = 640, int height = 480) {
  const int big_width = width + 60;
  cv::Mat big(height, big_width, CV_8UC1, cv::Scalar(128));
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> x(0, big_width - 1), y(0, height - 1), r(2, 14), g(0, 255);
  const long blobs = 3000L * big_width * height / (700L * 480L);
  for (long i = 0; i < blobs; ++i) {
    cv::rectangle(big, cv::Rect(x(rng), y(rng), r(rng), r(rng)), cv::Scalar(g(rng)), cv::FILLED);
  }
  SyntheticRgbd out;
  const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1, 0, 20 + shift_px, 0, 1, 0);
  cv::warpAffine(big, out.gray, warp, cv::Size(width, height), cv::INTER_LINEAR);
  out.depth_m.create(height, width, CV_32F);
  const float slope = 0.001f * 640.0f / static_cast<float>(width);  // same plane at every size
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u)
      out.depth_m.at<float>(v, u) = 1.5f + slope * static_cast<float>(u + v);
  }
  return out;
}

// the TUM-like 640x480 camera scaled to width x height
PinholeCamera ScaledCamera(int width, int height) {
  const PinholeCamera base;
  const double s = static_cast<double>(width) / base.width;
  return {.width = width, .height = height, .fx = base.fx * s, .fy = base.fy * s,
          .cx = (base.cx + 0.5) * s - 0.5, .cy = (base.cy + 0.5) * s - 0.5};
}

void BM_OrbExtract1000(benchmark::State& state) {
  const SyntheticRgbd in = MakeInput(0.0);
  OrbExtractor extractor;
  for (auto _ : state) {
    OrbFeatures f = extractor.Extract(in.gray);
    benchmark::DoNotOptimize(f.descriptors.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OrbExtract1000)->Unit(benchmark::kMillisecond);

// behind a full-height band over the left 60 % of the image: the free keypoints alone (Arg 0,
// MaskedKeypoints::kDrop) or those inside the band as well (Arg 1, kFlag)
void BM_OrbExtractBehindBand(benchmark::State& state) {
  const SyntheticRgbd in = MakeInput(0.0);
  cv::Mat band(in.gray.size(), CV_8UC1, cv::Scalar(0));
  band.colRange(0, 384).setTo(255);
  const MaskedKeypoints masked =
      state.range(0) == 0 ? MaskedKeypoints::kDrop : MaskedKeypoints::kFlag;
  OrbExtractor extractor;
  std::size_t keypoints = 0;
  for (auto _ : state) {
    OrbFeatures f = extractor.Extract(in.gray, band, masked);
    keypoints = f.keypoints.size();
    benchmark::DoNotOptimize(f.descriptors.data);
  }
  state.counters["keypoints"] = static_cast<double>(keypoints);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OrbExtractBehindBand)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MatchByProjection(benchmark::State& state) {
  const PinholeCamera cam;
  OrbExtractor extractor;
  const SyntheticRgbd a = MakeInput(0.0);
  const SyntheticRgbd b = MakeInput(3.0);
  const Frame fa = MakeFrame(extractor.Extract(a.gray), a.depth_m, cam, 40.0, 0.0);
  const Frame fb = MakeFrame(extractor.Extract(b.gray), b.depth_m, cam, 40.0, 0.0);
  // every keypoint of a is a "map point" predicted 3 px to the right, searched at radius 15
  std::vector<ProjectedPoint> points;
  for (std::size_t i = 0; i < fa.Size(); ++i) {
    points.push_back({static_cast<int>(i), fa.uv[i] + Eigen::Vector2d(3.0, 0.0), -1.0, fa.octave[i],
                      15.0, &fa.descriptors[i]});
  }
  const ProjectionMatchOptions options{.ratio = 1.0, .levels_above = 1};
  std::vector<int> point_of_kp;
  for (auto _ : state) {
    point_of_kp.assign(fb.Size(), -1);
    benchmark::DoNotOptimize(MatchByProjection(fb, points, options, point_of_kp));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(points.size()));
}
BENCHMARK(BM_MatchByProjection)->Unit(benchmark::kMillisecond);

void BM_OptimizePose400(benchmark::State& state) {
  const PinholeCamera cam;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(1.0, 4.0);
  std::normal_distribution<double> noise(0.0, 0.7);
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.translation() = Eigen::Vector3d(0.02, -0.01, 0.03);
  std::vector<PoseObservation> obs;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d pc(xy(rng), xy(rng), z(rng));
    PoseObservation o;
    o.p_in_world = truth.inverse() * pc;
    o.uv = cam.Project(pc) + Eigen::Vector2d(noise(rng), noise(rng));
    o.u_right = o.uv.x() - 40.0 / pc.z();
    if (i % 10 == 0) o.uv += Eigen::Vector2d(30.0, 20.0);  // 10 % outliers
    obs.push_back(o);
  }
  for (auto _ : state) {
    // from the identity, about 4 cm and no rotation off
    benchmark::DoNotOptimize(
        OptimizePose(obs, Eigen::Isometry3d::Identity(), cam, {.bf_px_m = 40.0}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OptimizePose400)->Unit(benchmark::kMillisecond);

// a warmed-up tracker alternates between two shifted views; each iteration is one frame
void TrackAlternatingViews(benchmark::State& state, const RgbdOdometryOptions& options, int width,
                           int height) {
  const PinholeCamera cam = ScaledCamera(width, height);
  const SyntheticRgbd a = MakeInput(0.0, width, height);
  const SyntheticRgbd b = MakeInput(2.0 * width / 640.0, width, height);
  RgbdOdometry odometry(cam, options);
  double t_s = 0.0;
  for (int i = 0; i < 4; ++i, t_s += 1.0 / 30)
    odometry.Track(i % 2 ? b.gray : a.gray, i % 2 ? b.depth_m : a.depth_m, t_s);
  int i = 0;
  long long features = 0, keyframes = 0;
  for (auto _ : state) {
    const SyntheticRgbd& in = (i++ % 2) ? b : a;
    const FrameResult r = odometry.Track(in.gray, in.depth_m, t_s);
    features += r.stats.features;
    keyframes += r.stats.keyframe ? 1 : 0;
    benchmark::DoNotOptimize(r);
    t_s += 1.0 / 30;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["features"] = benchmark::Counter(static_cast<double>(features),
                                                  benchmark::Counter::kAvgIterations);
  state.counters["keyframe_share"] = benchmark::Counter(static_cast<double>(keyframes),
                                                        benchmark::Counter::kAvgIterations);
}

void BM_VoFrame(benchmark::State& state) { TrackAlternatingViews(state, {}, 640, 480); }
BENCHMARK(BM_VoFrame)->Unit(benchmark::kMillisecond);

// scaling: one VO frame at 640x480 against the number of ORB features kept
void BM_ScalingVoFeatures(benchmark::State& state) {
  RgbdOdometryOptions options;
  options.orb.num_features = static_cast<int>(state.range(0));
  options.min_init_features = std::min(options.min_init_features, options.orb.num_features / 2);
  TrackAlternatingViews(state, options, 640, 480);
}
BENCHMARK(BM_ScalingVoFeatures)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);

// scaling: one VO frame with 1000 features against the image size (4:3, range(0) = width)
void BM_ScalingVoResolution(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  TrackAlternatingViews(state, {}, width, width * 3 / 4);
}
BENCHMARK(BM_ScalingVoResolution)->Arg(320)->Arg(640)->Arg(960)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace doaslam::vo
