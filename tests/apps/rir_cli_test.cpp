// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam rir`: the written WAV holds the image-source RIRs (one float channel per microphone,
// taps not normalised), and every bad parameter is named with exit code 2.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/dataset/audio_io.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

// Anechoic room, high-pass off: one channel per microphone, the requested length, and taps that sum
// to 1/(4πr), i.e. written without normalisation.
TEST(RirCli, AnechoicWavCarriesInverse4PiRPerMicrophone) {
  doaslam::testing::TempDir tmp;
  const auto wav = tmp.Path() / "rir.wav";
  const CliRun run = Doaslam(
      "rir --room 6,5,3 --source 1.5,2,1.5 --mics '3.5,3,1.2;3.5,3.04,1.2' --beta 0,0,0,0,0,0 "
      "--samples 800 --no-highpass -o " + wav.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const doaslam::AudioSignal rir = doaslam::dataset::ReadWav(wav);
  EXPECT_EQ(rir.sample_rate_hz, 16000.0);
  ASSERT_EQ(rir.NumChannels(), 2);
  EXPECT_EQ(rir.NumFrames(), 800);
  const Eigen::Vector3d src(1.5, 2.0, 1.5);
  const Eigen::Vector3d mics[2] = {{3.5, 3.0, 1.2}, {3.5, 3.04, 1.2}};
  for (int m = 0; m < 2; ++m) {
    const double r = (mics[m] - src).norm();
    EXPECT_NEAR(rir.samples.row(m).cast<double>().sum() * 4.0 * std::numbers::pi * r, 1.0, 1e-3);
  }
}

// With --t60 the length defaults to T60·fs and the high-pass removes the DC sum.
TEST(RirCli, T60GivesDefaultLengthAndHighPassedTaps) {
  doaslam::testing::TempDir tmp;
  const auto wav = tmp.Path() / "rir.wav";
  const CliRun run = Doaslam(
      "rir --room 6,5,3 --source 1.5,2,1.5 --mics 3.5,3,1.2 --t60 0.3 --fs 8000 -o " +
      wav.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const doaslam::AudioSignal rir = doaslam::dataset::ReadWav(wav);
  EXPECT_EQ(rir.NumFrames(), 2400);
  EXPECT_LT(std::abs(rir.samples.cast<double>().sum()),
            1e-3 * rir.samples.cast<double>().cwiseAbs().sum());
}

TEST(RirCli, BadInputNamesParameterWithExitCode2) {
  doaslam::testing::TempDir tmp;
  const std::string out = " -o " + (tmp.Path() / "rir.wav").string();
  const std::string base = "rir --room 6,5,3 --mics 3,3,1.2 ";
  const CliRun room = Doaslam("rir --room -6,5,3 --mics 3,3,1.2 --source 1,2,1 --t60 0.3" + out);
  EXPECT_EQ(room.exit_code, 2);
  EXPECT_TRUE(Contains(room.output, "--room '-6,5,3': every side must be > 0 m")) << room.output;
  struct Case {
    std::string args;
    std::string expected;
  };
  const Case cases[] = {
      {"--source 7,2,1 --t60 0.3",
       "source = (7, 2, 1) m is not strictly inside the room (6, 5, 3) m"},
      {"--source 1,2,1 --beta 0.5,0.5,1.2,0.5,0.5,0.5",
       "--beta '0.5,0.5,1.2,0.5,0.5,0.5': coefficient 3 (wall y=0) is 1.2; expected 0 <= beta < 1"},
      {"--source 1,2,1 --t60 100000",
       "--t60 100000 s at --fs 16000 Hz is a response of 1.6e+09 samples"},
      {"--source 1,2,1 --t60 0.01", "t60_s = 0.01"},
      {"--source 1,2,1 --t60 -1", "--t60: must be > 0, got -1"},
      {"--source 1,2,1 --t60 0.3 --fs 0", "--fs: must be >= 250, got 0"},
      {"--source 1,2,1 --t60 0.3 --c 0", "--c: must be > 0, got 0"},
      {"--source 1,2,1 --t60 0.3 --samples -5", "--samples: must be >= 0, got -5"},
      {"--source 1,2,1 --t60 0.3 --order -2", "--order: must be >= -1, got -2"},
      {"--source 1,2,1 --t60 0.3 --threads -3", "--threads: must be >= 0, got -3"},
      {"--source 3,3,1.2 --t60 0.3", "source = (3, 3, 1.2) m is at microphone 0 = (3, 3, 1.2) m"},
      {"--source 1,2,1 --t60 0.3 --mic-type figure8", "mic type 'figure8'"},
      {"--source nan,2,1 --t60 0.3", "not a finite number"},
      {"--source 1,2,1", "either --t60"}};
  for (const Case& c : cases) {
    const CliRun run = Doaslam(base + c.args + out);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_TRUE(Contains(run.output, c.expected)) << c.args << "\n" << run.output;
    if (!Contains(c.args, "nan")) {
      EXPECT_FALSE(Contains(run.output, "nan")) << run.output;
    }
  }
}

}  // namespace
