// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::TempDir;

Calibration FullCalibration() {
  Calibration c;
  c.camera = {.width = 320, .height = 240, .fx = 262.5, .fy = 261.25, .cx = 159.5, .cy = 119.75,
              .distortion = {0.1, -0.2, 0.001, -0.002, 0.3}};
  c.depth_scale = 1000.0;
  c.depth_disparity_sigma_px = 0.25;
  c.audio = AudioFormat{.sample_rate_hz = 16000.0, .channels = 7};
  c.array = AzureKinectArray();
  c.cam_from_array = AzureKinectCamFromArray();
  return c;
}

TEST(Calibration, WriteReadRoundTripIsExact) {
  TempDir dir;
  const Calibration written = FullCalibration();
  WriteCalibration(dir.Path() / "calibration.yaml", written);
  const Calibration read = ReadCalibration(dir.Path() / "calibration.yaml");
  EXPECT_EQ(read.camera, written.camera);
  EXPECT_EQ(read.depth_scale, written.depth_scale);
  EXPECT_EQ(read.depth_disparity_sigma_px, 0.25);
  EXPECT_EQ(read.audio, written.audio);
  ASSERT_TRUE(read.array.has_value());
  EXPECT_EQ(read.array->name, "azure-kinect");
  EXPECT_EQ(read.array->mic_positions_m, written.array->mic_positions_m);
  EXPECT_TRUE(read.cam_from_array.matrix().isApprox(written.cam_from_array.matrix(), 1e-15));
}

// A calibration built in code meets the same rigidity rule as T_cam_array in the file, and
// nothing is written when it fails.
TEST(Calibration, WritingANonRigidCamFromArrayIsRefused) {
  TempDir dir;
  Calibration c = FullCalibration();
  c.cam_from_array.linear() *= 1.01;  // a 1 % scale: R^T R - I = 0.0201
  ExpectErrorContaining<ConfigError>(
      [&] { WriteCalibration(dir.Path() / "calibration.yaml", c); },
      {"Calibration: cam_from_array is not a rigid transform"});
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "calibration.yaml"));
  c.cam_from_array = AzureKinectCamFromArray();
  c.cam_from_array.linear() = -c.cam_from_array.linear();  // a reflection: det = -1
  ExpectErrorContaining<ConfigError>([&] { c.Validate(); }, {"cam_from_array"});
  // a NaN translation would be written as "nan", which the reader then refuses
  c.cam_from_array = AzureKinectCamFromArray();
  c.cam_from_array.translation().x() = std::numeric_limits<double>::quiet_NaN();
  ExpectErrorContaining<ConfigError>(
      [&] { WriteCalibration(dir.Path() / "calibration.yaml", c); },
      {"cam_from_array is not a rigid transform (finite,"});
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "calibration.yaml"));
}

// below one unit per metre a 16-bit depth image cannot hold a depth in metres (1e-40 turned every
// depth into inf)
TEST(Calibration, DepthScaleOutsideWhat16BitDepthCanHoldIsRefused) {
  Calibration c = FullCalibration();
  for (double scale : {1e-40, 0.5, 1e7}) {
    c.depth_scale = scale;
    ExpectErrorContaining<ConfigError>([&] { c.Validate(); }, {"Calibration::depth_scale = "});
  }
  c.depth_scale = 5000.0;
  EXPECT_NO_THROW(c.Validate());
}

TEST(Calibration, BuiltinArrayByNameAndDefaults) {
  TempDir dir;
  const auto file = dir.Write("c.yaml",
                              "camera: {width: 640, height: 480, fx: 500, fy: 500, cx: 320, cy: 240}\n"
                              "array: {name: azure-kinect}\n");
  const Calibration c = ReadCalibration(file);
  EXPECT_EQ(c.depth_scale, 5000.0);
  EXPECT_EQ(c.depth_disparity_sigma_px, 1.0);
  EXPECT_FALSE(c.camera.HasDistortion());
  ASSERT_TRUE(c.array.has_value());
  EXPECT_EQ(c.array->NumMics(), 7);
  EXPECT_TRUE(c.cam_from_array.isApprox(AzureKinectCamFromArray()));
  EXPECT_EQ(ReadArrayGeometry(file).NumMics(), 7);
}

struct BadCalibration {
  std::string name;
  std::string yaml;
  std::vector<std::string> parts;  // substrings the message must contain
};

// gtest prints this in test names instead of the bytes of the struct
void PrintTo(const BadCalibration& c, std::ostream* os) { *os << c.name; }

class BadCalibrationTest : public ::testing::TestWithParam<BadCalibration> {};

TEST_P(BadCalibrationTest, MessageNamesFileLineAndKey) {
  TempDir dir;
  const auto file = dir.Write("calibration.yaml", GetParam().yaml);
  ExpectErrorContaining<InputError>([&] { ReadCalibration(file); }, GetParam().parts);
}

constexpr const char* kCameraHead = "camera:\n  width: 640\n  height: 480\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCalibrationTest,
    ::testing::Values(
        BadCalibration{"unknown_key",
                       std::string(kCameraHead) + "  fxx: 500\n  fy: 500\n  cx: 320\n  cy: 240\n",
                       {"calibration.yaml:4: unknown key 'fxx' in camera"}},
        BadCalibration{"missing_key", std::string(kCameraHead) + "  fy: 500\n  cx: 320\n  cy: 240\n",
                       {"calibration.yaml:2: camera: missing key 'fx'"}},
        BadCalibration{"not_a_number",
                       std::string(kCameraHead) + "  fx: abc\n  fy: 500\n  cx: 320\n  cy: 240\n",
                       {"calibration.yaml:4: camera.fx: expected a number, got 'abc'"}},
        BadCalibration{"negative_focal",
                       std::string(kCameraHead) + "  fx: -5\n  fy: 500\n  cx: 320\n  cy: 240\n",
                       {"calibration.yaml:4: camera.fx: PinholeCamera::fx = -5; violated: "}},
        BadCalibration{"short_distortion",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\n  distortion: [0, 0]\n",
                       {"calibration.yaml:8: camera.distortion: expected 5 numbers, got 2"}},
        BadCalibration{"top_level_typo",
                       std::string(kCameraHead) + "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\nadio: {}\n",
                       {"calibration.yaml:8: unknown key 'adio'"}},
        BadCalibration{"channel_mismatch",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\naudio: {sample_rate_hz: 16000, "
                           "channels: 4}\narray: {name: azure-kinect}\n",
                       {"calibration.yaml:8", "audio has 4 channels but the array has 7"}},
        BadCalibration{"depth_scale_below_a_unit_per_metre",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\n  depth_scale: 0.5\n",
                       {"calibration.yaml:8: camera.depth_scale: Calibration::depth_scale = 0.5; "
                        "violated: 1 <= depth_scale <= 1e+06"}},
        BadCalibration{"depth_disparity_sigma_zero",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\n  depth_disparity_sigma_px: 0\n",
                       {"calibration.yaml:8: camera.depth_disparity_sigma_px: "
                        "Calibration::depth_disparity_sigma_px = 0; violated: "
                        "depth_disparity_sigma_px > 0 && depth_disparity_sigma_px <= 100"}},
        BadCalibration{"depth_disparity_sigma_nan",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\n  depth_disparity_sigma_px: .nan\n",
                       {"calibration.yaml:8: camera.depth_disparity_sigma_px"}},
        BadCalibration{"audio_rate_beyond_range",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\naudio:\n  sample_rate_hz: 1e9\n"
                           "  channels: 7\n",
                       {"calibration.yaml:9: audio.sample_rate_hz: AudioFormat::sample_rate_hz = "
                        "1e+09; violated: 250 <= sample_rate_hz <= 384000"}},
        BadCalibration{"no_audio_channel",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\naudio:\n  sample_rate_hz: 16000\n"
                           "  channels: 0\n",
                       {"calibration.yaml:10: audio.channels: AudioFormat::channels = 0; "
                        "violated: channels > 0"}},
        BadCalibration{"not_rigid",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\nT_cam_array: [2, 0, 0, 0, 0, 1, 0, "
                           "0, 0, 0, 1, 0, 0, 0, 0, 1]\n",
                       {"calibration.yaml:8: T_cam_array: expected a rigid 4x4 transform"}},
        BadCalibration{"one_mic",
                       std::string(kCameraHead) +
                           "  fx: 5\n  fy: 5\n  cx: 3\n  cy: 2\narray:\n  name: mono\n  "
                           "mic_positions_m: [[0, 0, 0]]\n",
                       {"calibration.yaml:9: array: ", "1 microphone(s); at least 2 are needed"}},
        BadCalibration{"width_beyond_int",
                       "camera:\n  width: 4294967936\n  height: 480\n  fx: 5\n  fy: 5\n  cx: 3\n"
                       "  cy: 2\n",
                       {"calibration.yaml:2: camera.width: integer 4294967936 is out of range"}},
        BadCalibration{"syntax", "camera: [1, 2\n", {"calibration.yaml:", "YAML syntax error"}}),
    [](const auto& info) { return info.param.name; });

// `doaslam doa --geometry` reads the array alone, with the same rules and messages
TEST(ReadArrayGeometry, RefusesABadArrayAtItsLine) {
  TempDir dir;
  const auto file = dir.Write("geometry.yaml", "array:\n  name: pair\n  mic_positions_m:\n"
                                               "    - [0, 0, 0]\n    - [0, 0, 0]\n");
  ExpectErrorContaining<InputError>(
      [&] { ReadArrayGeometry(file); },
      {"geometry.yaml:2: array: ", "ArrayGeometry 'pair': microphones 0 and 1 coincide"});
}

TEST(TumDefaultCalibration, ChosenByFolderName) {
  std::string note;
  const Calibration fr1 = TumDefaultCalibration("/data/rgbd_dataset_freiburg1_xyz", &note);
  EXPECT_EQ(fr1.camera.fx, 517.3);
  EXPECT_EQ(fr1.camera.distortion[0], 0.2624);
  EXPECT_NE(note.find("freiburg1"), std::string::npos);

  const Calibration fr3 = TumDefaultCalibration("/data/fr3_walking_xyz/", &note);
  EXPECT_EQ(fr3.camera.fx, 535.4);
  EXPECT_FALSE(fr3.camera.HasDistortion());

  const Calibration ros = TumDefaultCalibration("/data/my_recording", &note);
  EXPECT_EQ(ros.camera.fx, 525.0);
  EXPECT_EQ(ros.camera.cx, 319.5);
  EXPECT_EQ(note.rfind("warning:", 0), 0u) << note;
}

}  // namespace
}  // namespace doaslam::dataset
