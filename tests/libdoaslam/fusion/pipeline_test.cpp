// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The two-thread pipeline on a synthetic textured room with one sound source in free field.
#include "doaslam/fusion/pipeline.hpp"

#include <cmath>
#include <thread>
#include <limits>
#include <chrono>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/free_field_synth.hpp"
#include "support/temp_dir.hpp"
#include "support/textured_room.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

const PinholeCamera kCam;  // 640x480, f = 525 px
constexpr int kFrames = 45;           // 1.5 s at 30 Hz
constexpr double kFs = 16000.0;
constexpr double kSourceDeg = 20.0;   // left of the optical axis

struct Fixture {
  std::vector<test::RgbdImage> images;
  AudioSignal audio;
  Fixture() {
    const test::TexturedRoom room;
    for (int k = 0; k < kFrames; ++k) images.push_back(room.Render(kCam, test::SyntheticPath(k)));
    const auto n = static_cast<Eigen::Index>(kFrames / 30.0 * kFs);
    const test::SynthSource source{[](double) { return test::Deg(kSourceDeg); }, test::SteadyNoise(n, kFs, 0.0, 3)};
    audio = {.sample_rate_hz = kFs, .samples = test::SynthesizeFreeField(AzureKinectArray(), {source}, kFs, 20.0, 4)};
  }
};

const Fixture& Data() {
  static const Fixture fixture;
  return fixture;
}

struct MethodRun {
  std::vector<PipelineFrame> frames;
  std::size_t doa_frames = 0;
  PipelineTimings timings;
};

// image k is stamped k * interval_s (the rendered images are 1/30 s apart along the path; a longer
// interval replays the same images more slowly)
MethodRun RunMethod(const std::string& method, const PipelineOptions& options = {}, bool with_audio = true,
                    bool with_oracle = true, int frames = kFrames, double audio_start_s = 0.0,
                    double interval_s = 1.0 / 30.0) {
  FusionPipeline pipeline(ParseMethod(method), kCam, AzureKinectCamFromArray(), AzureKinectArray(), options);
  int next = 0;
  MethodRun run;
  run.timings = pipeline.Run(
      with_audio ? &Data().audio : nullptr, audio_start_s, interval_s,
      [&](RgbdInput& in) {
        if (next >= frames) return false;
        in.t_s = next * interval_s;
        in.image = Data().images[static_cast<std::size_t>(next)].gray;
        in.depth_m = Data().images[static_cast<std::size_t>(next)].depth_m;
        if (with_oracle) {
          in.oracle_mask = cv::Mat(kCam.height, kCam.width, CV_8UC1, cv::Scalar(0));
          in.oracle_mask.colRange(0, 60).setTo(255);
        }
        ++next;
        return true;
      },
      [&](const RgbdInput&, const PipelineFrame& f) { run.frames.push_back(f); },
      [&](const DoaFrame&) { ++run.doa_frames; });
  return run;
}

std::size_t FirstPose(const MethodRun& run) {
  std::size_t k = 0;
  while (k < run.frames.size() && run.frames[k].odometry.state == vo::TrackingState::kNotInitialised) ++k;
  return k;
}

double PathError_m(const MethodRun& run) {
  // poses relative to the first one against the rendered path
  double worst = 0.0;
  const std::size_t first = FirstPose(run);
  if (first == run.frames.size()) return 1e9;
  const Eigen::Isometry3d first_est = run.frames[first].odometry.world_from_cam;
  const Eigen::Isometry3d first_gt = test::SyntheticPath(static_cast<int>(first));
  for (std::size_t k = first; k < run.frames.size(); ++k) {
    const Eigen::Vector3d est = (first_est.inverse() * run.frames[k].odometry.world_from_cam).translation();
    const Eigen::Vector3d gt = (first_gt.inverse() * test::SyntheticPath(static_cast<int>(k))).translation();
    worst = std::max(worst, (est - gt).norm());
  }
  return worst;
}

TEST(FusionPipeline, DoaslamMasksTheSourceDirectionAndTracks) {
  const MethodRun run = RunMethod("doaslam");
  ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kFrames));
  // every STFT frame of the recording reaches the vision thread: (n - 256) / 128 + 1
  EXPECT_EQ(run.doa_frames, static_cast<std::size_t>((Data().audio.NumFrames() - 256) / 128 + 1));
  const int source_col = static_cast<int>(std::lround(kCam.cx - kCam.fx * std::tan(test::Deg(kSourceDeg))));
  int covered = 0;
  for (int k = 15; k < kFrames; ++k) {  // after 0.5 s of audio
    const cv::Mat& mask = run.frames[static_cast<std::size_t>(k)].mask;
    ASSERT_FALSE(mask.empty());
    covered += mask.at<std::uint8_t>(kCam.height / 2, source_col) != 0;
    EXPECT_LT(cv::countNonZero(mask), kCam.width * kCam.height / 2) << "frame " << k;
    EXPECT_EQ(mask.at<std::uint8_t>(kCam.height / 2, kCam.width - 1), 0) << "the right side stays free";
  }
  EXPECT_GE(covered, 27);  // at least 90 % of the frames after warm-up
  EXPECT_LT(PathError_m(run), 0.02);
  EXPECT_GT(run.timings.doa_compute_s, 0.0);
  EXPECT_NEAR(run.timings.audio_duration_s, 1.5, 1e-9);
}

// The odometry of a DOA method starts doa_warmup_s after the first audio sample, with the
// source already masked: no image before it gets a pose or costs odometry time.
TEST(FusionPipeline, DoaMethodsStartTheOdometryAfterTheLocalisersWarmUp) {
  for (const double audio_start_s : {0.0, 0.3}) {
    const MethodRun run = RunMethod("doaslam", {}, true, true, kFrames, audio_start_s);
    const std::size_t first = FirstPose(run);
    // 0.8 s after the audio start, at 30 Hz (images at k / 30 s)
    EXPECT_EQ(first, static_cast<std::size_t>(std::ceil((audio_start_s + 0.8) * 30.0 - 1e-9))) << audio_start_s;
    ASSERT_LT(first, run.frames.size());
    for (std::size_t k = 0; k < first; ++k) {
      EXPECT_EQ(run.frames[k].odometry.stats.total_ms, 0.0);
      EXPECT_FALSE(run.frames[k].mask.empty()) << "the zones are computed from the first image on";
    }
    EXPECT_EQ(run.frames[first].odometry.state, vo::TrackingState::kTracked);
    EXPECT_TRUE(run.frames[first].odometry.stats.keyframe);
    EXPECT_NE(cv::countNonZero(run.frames[first].mask), 0) << "the first keyframe is masked";
    EXPECT_LT(PathError_m(run), 0.02);
  }
  // without DOA the odometry starts on the first image; with no warm-up a DOA method does too
  EXPECT_EQ(FirstPose(RunMethod("vo", {}, false)), 0u);
  PipelineOptions options;
  options.doa_warmup_s = 0.0;
  EXPECT_EQ(FirstPose(RunMethod("doaslam", options, true, true, 3)), 0u);
  options.doa_warmup_s = -0.1;
  ExpectErrorContaining<ConfigError>(
      [&] { RunMethod("doaslam", options); },
      {"PipelineOptions::doa_warmup_s = -0.1", "violated: 0 <= doa_warmup_s <= 60"});
}

TEST(FusionPipeline, FixedZonesHaveTheConfiguredWidth) {
  PipelineOptions options;
  options.fixed_half_width_deg = 5.0;
  const MethodRun run = RunMethod("vo+doa", options);
  const cv::Mat& mask = run.frames.back().mask;
  const int lo = static_cast<int>(std::floor(kCam.cx - kCam.fx * std::tan(test::Deg(kSourceDeg + 5.0))));
  const int hi = static_cast<int>(std::ceil(kCam.cx - kCam.fx * std::tan(test::Deg(kSourceDeg - 5.0))));
  // the one zone at the peak spans 10 deg of columns
  const int width = cv::countNonZero(mask.row(0));
  EXPECT_NEAR(width, hi - lo + 1, 8);
  // and lies where the source is: the source sits on a grid azimuth, so only the sub-grid
  // refinement of the peak on a noisy map and the rounding of the band edges move the band; 3 px
  // is about 0.3 deg here (10-11 px per deg), while a peak one grid step off moves it ~50 px
  cv::Mat columns;
  cv::findNonZero(mask.row(0), columns);
  ASSERT_FALSE(columns.empty());
  const cv::Rect span = cv::boundingRect(columns);
  EXPECT_EQ(span.width, width) << "one contiguous band";
  EXPECT_NEAR(span.x, lo, 3);
  EXPECT_NEAR(span.x + span.width - 1, hi, 3);
  // the frame also reports the zones behind its mask: 5 deg either side of the source's peak
  const std::vector<SoundZone>& zones = run.frames.back().zones;
  ASSERT_FALSE(zones.empty());
  for (const SoundZone& zone : zones) {
    EXPECT_NEAR(zone.center_rad - zone.low_rad, test::Deg(5.0), 1e-12);
    EXPECT_NEAR(zone.high_rad - zone.center_rad, test::Deg(5.0), 1e-12);
    EXPECT_NEAR(zone.center_rad, test::Deg(kSourceDeg), test::Deg(0.5));
  }
}

TEST(FusionPipeline, PlainVoAndOracleMasks) {
  const MethodRun vo = RunMethod("vo", {}, /*with_audio=*/false);
  EXPECT_TRUE(vo.frames.back().mask.empty());
  EXPECT_EQ(vo.doa_frames, 0u);
  EXPECT_LT(PathError_m(vo), 0.02);
  const MethodRun oracle = RunMethod("vo+oracle", {}, false);
  EXPECT_EQ(cv::countNonZero(oracle.frames.back().mask.row(0)), 60);
}

TEST(FusionPipeline, MissingInputsAreClearErrors) {
  ExpectErrorContaining<InputError>([] { RunMethod("doaslam", {}, /*with_audio=*/false); },
                                    {"method 'doaslam' needs audio, and the sequence has none"});
  ExpectErrorContaining<InputError>([] { RunMethod("vo+oracle", {}, false, /*with_oracle=*/false); },
                                    {"vo+oracle needs a ground-truth mask for every image"});
  ExpectErrorContaining<InputError>(
      [] { FusionPipeline(ParseMethod("doaslam"), kCam, AzureKinectCamFromArray(), std::nullopt); },
      {"method 'doaslam' needs a microphone array in the calibration"});
}

// Bad odometry options are a ConfigError when the pipeline is built, before any thread runs.
TEST(FusionPipeline, BadOdometryOptionsFailBeforeTheRun) {
  PipelineOptions options;
  options.odometry.min_pose_inliers = 2;
  ExpectErrorContaining<ConfigError>(
      [&] { FusionPipeline(ParseMethod("doaslam"), kCam, AzureKinectCamFromArray(), AzureKinectArray(), options); },
      {"RgbdOdometryOptions::min_pose_inliers = 2"});
}

// A localiser error part-way through the recording ends the run with that error once the frames
// before it are used up, not after the remaining images ran without zones.
TEST(FusionPipeline, AnAudioErrorStopsTheRun) {
  AudioSignal audio = Data().audio;
  audio.samples(3, static_cast<Eigen::Index>(0.6 * kFs)) = std::numeric_limits<float>::quiet_NaN();
  FusionPipeline pipeline(ParseMethod("doaslam"), kCam, AzureKinectCamFromArray(), AzureKinectArray());
  int next = 0;
  std::size_t images_done = 0;
  ExpectErrorContaining<InputError>(
      [&] {
        pipeline.Run(
            &audio, 0.0, 1.0 / 30.0,
            [&](RgbdInput& in) {
              if (next >= kFrames) return false;
              in.t_s = next / 30.0;
              in.image = Data().images[static_cast<std::size_t>(next)].gray;
              in.depth_m = Data().images[static_cast<std::size_t>(next)].depth_m;
              ++next;
              return true;
            },
            [&](const RgbdInput&, const PipelineFrame&) { ++images_done; });
      },
      {"DoaLocalizer: non-finite audio sample"});
  // the audio up to the chunk holding the bad sample (1024 samples = 64 ms) covers the images
  // to about 0.6 s: 18 of the 45
  EXPECT_LE(images_done, 20u);
}

// A dropped image reports its own timestamp with the last pose, and no odometry statistics. The
// images come at 5 Hz, so that the odometry (tens of milliseconds per image) keeps up on any
// machine, however loaded, until decoding stalls for three image intervals.
TEST(FusionPipeline, RealtimeDropsAnImageTheVisionThreadIsLateFor) {
  PipelineOptions options;
  options.realtime = true;
  FusionPipeline pipeline(ParseMethod("vo"), kCam, AzureKinectCamFromArray(), AzureKinectArray(), options);
  constexpr double kInterval_s = 0.2;
  int next = 0;
  std::vector<std::pair<double, PipelineFrame>> frames;
  const PipelineTimings timings = pipeline.Run(
      nullptr, 0.0, kInterval_s,
      [&](RgbdInput& in) {
        if (next >= 15) return false;
        // decoding image 5 stalls for 0.6 s: it reaches the vision thread about 0.6 s after it
        // is due, image 6 0.4 s after (both later than one interval: dropped)
        if (next == 5) std::this_thread::sleep_for(std::chrono::milliseconds(600));
        in.t_s = next * kInterval_s;
        in.image = Data().images[static_cast<std::size_t>(next)].gray;
        in.depth_m = Data().images[static_cast<std::size_t>(next)].depth_m;
        ++next;
        return true;
      },
      [&](const RgbdInput& in, const PipelineFrame& f) { frames.emplace_back(in.t_s, f); });
  ASSERT_EQ(frames.size(), 15u);
  EXPECT_GE(timings.dropped, 2u);
  std::size_t dropped = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const auto& [t_s, f] = frames[k];
    EXPECT_EQ(f.odometry.t_s, t_s);
    if (k == 5 || k == 6) {
      EXPECT_TRUE(f.dropped) << "image " << k << " comes after the stall";
    }
    if (!f.dropped) continue;
    ++dropped;
    // an image before the stall is dropped only if the vision thread reaches it more than one
    // interval after it is due, i.e. if tracking the image before it took over two intervals
    // (0.4 s, against tens of milliseconds)
    EXPECT_GE(k, 5u) << "only images from the stall on are late";
    EXPECT_EQ(f.odometry.stats.total_ms, 0.0);
    EXPECT_TRUE(f.odometry.inlier_px.empty());
    EXPECT_TRUE(f.odometry.world_from_cam.isApprox(frames[k - 1].second.odometry.world_from_cam));
  }
  EXPECT_EQ(dropped, timings.dropped);
}

// Audio that starts before the camera is replayed from its own start: the image at t is due when
// the audio up to t has been heard, not half a second later. The sensor clock starts with the
// audio, 0.5 s before the first image; image k (at k * 0.2 s) is due L = 0.1 s + one chunk (1024
// samples, 64 ms) after its timestamp, at 0.5 + 0.2 k + 0.164 s, and is dropped if the vision
// thread reaches it more than one interval after that. It reaches image k + 1 when it is done with
// image k, or at its due time if sooner; so at 5 Hz an image is dropped only if the one before it
// took more than two intervals (0.4 s) from its due time to be done: waiting for the rest of its
// audio (at most a chunk and a DOA frame) and its mask and odometry (tens of milliseconds). None
// is. With the audio replayed behind the images instead, each image's audio would come 0.5 s
// after the image is due, more than the interval, and the image after each one that waited for
// it would be dropped.
TEST(FusionPipeline, RealtimeAudioStartingFirstKeepsImagesOnTime) {
  PipelineOptions options;
  options.realtime = true;
  constexpr double kInterval_s = 0.2;
  constexpr int kImages = 6;  // 0 to 1.0 s, within the recording (-0.5 to 1.0 s)
  const MethodRun run =
      RunMethod("doaslam", options, true, true, kImages, /*audio_start_s=*/-0.5, kInterval_s);
  ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kImages));
  EXPECT_EQ(run.timings.images, static_cast<std::size_t>(kImages));
  EXPECT_EQ(run.timings.dropped, 0u);
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    EXPECT_FALSE(run.frames[k].dropped) << "image " << k;
    // the odometry starts 0.8 s after the audio (at 0.3 s): images 2 to 5 were tracked
    if (k >= 2) {
      EXPECT_GT(run.frames[k].odometry.stats.total_ms, 0.0) << "image " << k;
    }
  }
  // the vision thread sleeps until the last image is due: 0.5 s of audio before the first image,
  // the images' span, and L
  const double latency_s = 0.5 * kInterval_s + options.audio_chunk_samples / kFs;
  EXPECT_GE(run.timings.wall_s, 0.5 + (kImages - 1) * kInterval_s + latency_s);
}

// Replaying at sensor rate cannot finish before the images' time span has passed.
TEST(FusionPipeline, RealtimeReplayKeepsSensorRate) {
  PipelineOptions options;
  options.realtime = true;
  const MethodRun run = RunMethod("doaslam", options, true, true, /*frames=*/15);
  EXPECT_EQ(run.frames.size(), 15u);
  EXPECT_GE(run.timings.wall_s, 14.0 / 30.0);
  EXPECT_EQ(run.timings.images, 15u);
}

}  // namespace
}  // namespace doaslam
