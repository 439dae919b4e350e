// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The simulator's option structs refuse values beyond what the synthesis can compute with: rates
// and lengths whose buffers would not fit in memory, image orders that would not finish, levels
// whose pressures leave the float range. Each refusal names the struct, the field and the value.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "doaslam/sim/array_synthesis.hpp"
#include "doaslam/sim/depth_noise.hpp"
#include "doaslam/sim/diffuse_noise.hpp"
#include "doaslam/sim/rir.hpp"
#include "doaslam/sim/robot_noise.hpp"
#include "doaslam/sim/sensor_model.hpp"
#include "doaslam/sim/shoebox_room.hpp"
#include "sim/test_signals.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::ExpectRefused;

constexpr int kIntMax = std::numeric_limits<int>::max();

TEST(SimOptionBounds, DefaultsAreValid) {
  EXPECT_NO_THROW(ShoeboxRoom{}.Validate());
  EXPECT_NO_THROW(RirOptions{}.Validate());
  EXPECT_NO_THROW(SynthesisOptions{}.Validate());
  EXPECT_NO_THROW(RobotNoiseOptions{}.Validate());
  EXPECT_NO_THROW(DiffuseNoiseOptions{}.Validate());
  EXPECT_NO_THROW(SensorOptions{}.Validate());
  EXPECT_NO_THROW(DepthNoiseOptions{}.Validate());
}

TEST(SimOptionBounds, AcousticsAndNoise) {
  ExpectRefused([] { ShoeboxRoom{.c_mps = 1e-300}.Validate(); }, "ShoeboxRoom::c_mps = 1e-300");
  ExpectRefused([] { RirOptions{.fs_hz = 1e9}.Validate(); }, "RirOptions::fs_hz = 1e+09");
  ExpectRefused([] { RirOptions{.num_samples = kIntMax}.Validate(); },
                "RirOptions::num_samples = 2147483647");
  ExpectRefused([] { RirOptions{.sinc_taps = kIntMax - 1}.Validate(); },
                "RirOptions::sinc_taps = 2147483646");
  ExpectRefused([] { RirOptions{.sinc_points_per_sample = kIntMax}.Validate(); },
                "RirOptions::sinc_points_per_sample = 2147483647");
  ExpectRefused([] { SynthesisOptions{.fs_hz = 1e300}.Validate(); },
                "SynthesisOptions::fs_hz = 1e+300");
  ExpectRefused([] { SynthesisOptions{.block_samples = 1 << 28}.Validate(); },
                "SynthesisOptions::block_samples = 268435456");
  ExpectRefused([] { SynthesisOptions{.early_max_order = kIntMax}.Validate(); },
                "SynthesisOptions::early_max_order = 2147483647");
  ExpectRefused([] { SynthesisOptions{.late_samples = kIntMax}.Validate(); },
                "SynthesisOptions::late_samples = 2147483647");
  ExpectRefused([] { SynthesisOptions{.direct_sinc_taps = 1 << 28}.Validate(); },
                "SynthesisOptions::direct_sinc_taps = 268435456");
  ExpectRefused([] { RobotNoiseOptions{.num_harmonics = kIntMax}.Validate(); },
                "RobotNoiseOptions::num_harmonics = 2147483647");
  ExpectRefused([] { RobotNoiseOptions{.tonal_db_spl_1m = 1e300}.Validate(); },
                "RobotNoiseOptions::tonal_db_spl_1m = 1e+300");
  ExpectRefused([] { RobotNoiseOptions{.v_ref_mps = 1e-300}.Validate(); },
                "RobotNoiseOptions::v_ref_mps = 1e-300");
  ExpectRefused([] { DiffuseNoiseOptions{.segment_samples = kIntMax - 1}.Validate(); },
                "DiffuseNoiseOptions::segment_samples = 2147483646");
  ExpectRefused([] { DiffuseNoiseOptions{.rms = 1e300}.Validate(); },
                "DiffuseNoiseOptions::rms = 1e+300");
  ExpectRefused([] { SensorOptions{.dbfs_at_94_db_spl = 1e300}.Validate(); },
                "SensorOptions::dbfs_at_94_db_spl = 1e+300");
  ExpectRefused([] { SensorOptions{.output_rate_hz = 1.0}.Validate(); },
                "SensorOptions::output_rate_hz = 1");
}

// libsamplerate converts by at most 256 either way: 384 kHz to 1 kHz is refused by name
TEST(SimOptionBounds, SensorRateConversionBeyondLibsamplerate) {
  const AudioSignal pressure{.sample_rate_hz = 384000.0,
                             .samples = testing::WhiteNoise(4000, 1).transpose()};
  ExpectErrorContaining<InputError>(
      [&] { Digitize(pressure, {.output_rate_hz = 1000.0}); },
      {"SensorOptions::output_rate_hz: Resample: 384000 Hz to 1000 Hz is a factor beyond 256"});
}

TEST(SimOptionBounds, DepthNoise) {
  ExpectRefused([] { DepthNoiseOptions{.shift_std_px = 1e300}.Validate(); },
                "DepthNoiseOptions::shift_std_px = 1e+300");
  ExpectRefused([] { DepthNoiseOptions{.focal_px = 1e-300}.Validate(); },
                "DepthNoiseOptions::focal_px = 1e-300");
  ExpectRefused([] { DepthNoiseOptions{.baseline_m = 1e-300}.Validate(); },
                "DepthNoiseOptions::baseline_m = 1e-300");
  ExpectRefused([] { DepthNoiseOptions{.subpixel = 1e300}.Validate(); },
                "DepthNoiseOptions::subpixel = 1e+300");
  ExpectRefused([] { DepthNoiseOptions{.inverse_depth_std = 1e300}.Validate(); },
                "DepthNoiseOptions::inverse_depth_std = 1e+300");
}

}  // namespace
}  // namespace doaslam::sim
