// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Every option struct refuses values beyond what its consumers can compute with: windows whose
// buffers would not fit in memory, loops that would not end, parameters that overflow the
// arithmetic. Each refusal names the struct, the field and the value.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/audio/stft.hpp"
#include "doaslam/doa/candidate_grid.hpp"
#include "doaslam/doa/dprtf_estimator.hpp"
#include "doaslam/doa/gcc_phat.hpp"
#include "doaslam/doa/music.hpp"
#include "doaslam/doa/peak_picker.hpp"
#include "doaslam/doa/srp_phat.hpp"
#include "doaslam/error.hpp"
#include "doaslam/fusion/level_surfaces.hpp"
#include "doaslam/fusion/pipeline.hpp"
#include "doaslam/fusion/sound_zone.hpp"
#include "doaslam/fusion/source_surface.hpp"
#include "doaslam/fusion/zone_masker.hpp"
#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/pose_optimizer.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectRefused;

constexpr int kIntMax = std::numeric_limits<int>::max();

TEST(OptionBounds, DefaultsAreValid) {
  EXPECT_NO_THROW(StftOptions{}.Validate());
  EXPECT_NO_THROW(CandidateGridOptions{}.Validate());
  EXPECT_NO_THROW(PeakOptions{}.Validate());
  EXPECT_NO_THROW(DprtfOptions{}.Validate());
  EXPECT_NO_THROW(SrpPhatOptions{}.Validate());
  EXPECT_NO_THROW(MusicOptions{}.Validate());
  EXPECT_NO_THROW(GccPhatOptions{}.Validate());
  EXPECT_NO_THROW(vo::PoseOptimizerOptions{}.Validate());
  EXPECT_NO_THROW(FloorOptions{}.Validate());
  EXPECT_NO_THROW(SourceSurfaceOptions{}.Validate());
  EXPECT_NO_THROW(DepthRefineOptions{}.Validate());
  EXPECT_NO_THROW(ZoneMaskOptions{}.Validate());
  EXPECT_NO_THROW(PipelineOptions{}.Validate());
  EXPECT_NO_THROW(AzureKinectArray().Validate());
}

TEST(OptionBounds, AudioAndDoa) {
  ExpectRefused([] { StftOptions{.frame_samples = 1 << 30}.Validate(); },
                "StftOptions::frame_samples = 1073741824");
  ExpectRefused([] { StftOptions{.sample_rate_hz = 1e300}.Validate(); },
                "StftOptions::sample_rate_hz = 1e+300");
  ExpectRefused([] { CandidateGridOptions{.num_azimuths = 3601}.Validate(); },
                "CandidateGridOptions::num_azimuths = 3601");
  ExpectRefused([] { CandidateGridOptions{.speed_of_sound_mps = 1e-300}.Validate(); },
                "CandidateGridOptions::speed_of_sound_mps = 1e-300");
  ExpectRefused([] { PeakOptions{.max_peaks = kIntMax}.Validate(); },
                "PeakOptions::max_peaks = 2147483647");
  ExpectRefused([] { DprtfOptions{.ctf_length = 100000}.Validate(); },
                "DprtfOptions::ctf_length = 100000");
  ExpectRefused([] { DprtfOptions{.min_window_frames = kIntMax}.Validate(); },
                "DprtfOptions::min_window_frames = 2147483647");
  ExpectRefused([] { SrpPhatOptions{.window_frames = 10001}.Validate(); },
                "SrpPhatOptions::window_frames = 10001");
  ExpectRefused([] { MusicOptions{.window_frames = kIntMax}.Validate(); },
                "MusicOptions::window_frames = 2147483647");
  ExpectRefused([] { GccPhatOptions{.window_frames = kIntMax}.Validate(); },
                "GccPhatOptions::window_frames = 2147483647");
  ArrayGeometry spread = AzureKinectArray();
  spread.mic_positions_m(0, 3) = 1e300;
  ExpectRefused([&] { spread.Validate(); }, "not finite or beyond 10 m");
}

TEST(OptionBounds, FusionAndOdometry) {
  ExpectRefused([] { vo::PoseOptimizerOptions{.rounds = kIntMax}.Validate(); },
                "PoseOptimizerOptions::rounds = 2147483647");
  ExpectRefused([] { FloorOptions{.iterations = 10001}.Validate(); },
                "FloorOptions::iterations = 10001");
  ExpectRefused([] { FloorOptions{.pixel_step = kIntMax}.Validate(); },
                "FloorOptions::pixel_step = 2147483647");
  ExpectRefused([] { SourceSurfaceOptions{.pixel_step = kIntMax}.Validate(); },
                "SourceSurfaceOptions::pixel_step = 2147483647");
  ExpectRefused([] { DepthRefineOptions{.dilate_px = 100000}.Validate(); },
                "DepthRefineOptions::dilate_px = 100000");
  ExpectRefused([] { ZoneMaskOptions{.dilate_px = kIntMax}.Validate(); },
                "ZoneMaskOptions::dilate_px = 2147483647");
  ExpectRefused([] { ZoneMaskOptions{.sample_step_deg = 1e-9}.Validate(); },
                "ZoneMaskOptions::sample_step_deg = 1e-09");
  ExpectRefused([] { PipelineOptions{.queue_frames = kIntMax}.Validate(); },
                "PipelineOptions::queue_frames = 2147483647");
  PinholeCamera camera{.width = 640, .height = 480, .fx = 500, .fy = 500, .cx = 319.5, .cy = 239.5};
  EXPECT_NO_THROW(camera.Validate());
  PinholeCamera far = camera;
  far.fx = 1e300;
  ExpectRefused([&] { far.Validate(); }, "PinholeCamera::fx = 1e+300");
  far = camera;
  far.cx = 1e300;
  ExpectRefused([&] { far.Validate(); }, "PinholeCamera::cx = 1e+300");
  far = camera;
  far.distortion[4] = 1e300;
  ExpectRefused([&] { far.Validate(); }, "PinholeCamera::distortion[4] = 1e+300");
}

}  // namespace
}  // namespace doaslam
