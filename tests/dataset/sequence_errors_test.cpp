// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Opening a damaged sequence fails with a message naming the file and the rule.
#include <fstream>

#include <sndfile.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::TempDir;

class DamagedSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(3, 9), seq_);
  }
  TempDir tmp_;
  std::filesystem::path seq_ = tmp_.Path() / "seq";
};

TEST_F(DamagedSequence, MissingImageFile) {
  const auto victim = seq_ / Sequence::Open(seq_).Frames()[1].depth_path;
  std::filesystem::remove(victim);
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"depth.txt: entry 2", victim.filename().string(), "does not exist"});
}

TEST_F(DamagedSequence, AudioChannelsDifferFromCalibration) {
  AudioSignal stereo{.sample_rate_hz = 16000.0, .samples = Eigen::MatrixXf::Zero(2, 100)};
  WriteWav(seq_ / "audio.wav", stereo);
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"audio.wav", "has 2 channels but the calibration", "says 7"});
}

TEST_F(DamagedSequence, EmptyAudio) {
  SF_INFO info{};
  info.samplerate = 16000;
  info.channels = 7;
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  sf_close(sf_open((seq_ / "audio.wav").c_str(), SFM_WRITE, &info));
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); }, {"audio.wav", "no audio samples"});
}

TEST_F(DamagedSequence, AudioWithoutStamp) {
  std::filesystem::remove(seq_ / "audio.txt");
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); }, {"audio.wav", "needs audio.txt"});
}

// The synthetic audio spans 999.9875–1000.0874 s (1600 samples at 16 kHz); DOA ground truth of
// another clock (an hour later) could score no estimate made from it.
TEST_F(DamagedSequence, DoaGroundTruthOutsideTheAudio) {
  auto labels = ReadDoaGroundTruth(seq_ / "doa_groundtruth.txt");
  for (auto& label : labels) label.t_s += 3600.0;
  WriteDoaGroundTruth(seq_ / "doa_groundtruth.txt", labels);
  ExpectErrorContaining<InputError>(
      [&] { Sequence::Open(seq_); },
      {(seq_ / "doa_groundtruth.txt").string() +
       ": its frames (4599.9875–4600.0755 s) do not overlap audio.wav (999.9875–1000.0874 s, "
       "from audio.txt); expected timestamps of the same clock"});
  // one frame inside the audio is an overlap
  labels.front().t_s = 1000.08;
  WriteDoaGroundTruth(seq_ / "doa_groundtruth.txt", labels);
  EXPECT_NO_THROW(Sequence::Open(seq_));
}

// Audio an hour after the images (audio.txt of another clock) would give no image a sound zone.
TEST_F(DamagedSequence, AudioOutsideTheImages) {
  std::filesystem::remove(seq_ / "doa_groundtruth.txt");
  WriteAudioStamp(seq_ / "audio.txt", {.t_first_sample_s = 4599.9875, .sample_rate_hz = 16000.0});
  ExpectErrorContaining<InputError>(
      [&] { Sequence::Open(seq_); },
      {(seq_ / "audio.wav").string() +
       ": its samples (4599.9875–4600.0874 s, from audio.txt) do not overlap the images "
       "(1000.0000–1000.0667 s, from rgb.txt); expected timestamps of the same clock"});
}

// A WAV cut short: libsndfile would read the samples that are left, 0.05 s of the 0.1 s.
TEST_F(DamagedSequence, TruncatedAudio) {
  const auto wav = seq_ / "audio.wav";
  const auto size = std::filesystem::file_size(wav);
  const auto header = size - 1600 * 7 * 4;  // 1600 frames of 7 float samples
  std::filesystem::resize_file(wav, header + 800 * 7 * 4);
  ExpectErrorContaining<InputError>(
      [&] { Sequence::Open(seq_); },
      {"'" + wav.string() + "' is truncated: its header announces 0.100 s of audio (44800 bytes "
       "of samples), the file holds 0.050 s (22400 bytes)"});
  ExpectErrorContaining<InputError>([&] { ReadWav(wav); }, {"is truncated"});
}

// source_id is an object's id: 7 is none of objects.yaml's 1 and 2.
TEST_F(DamagedSequence, DoaSourceThatIsNoObject) {
  auto labels = ReadDoaGroundTruth(seq_ / "doa_groundtruth.txt");
  labels[3].source_id = 7;
  WriteDoaGroundTruth(seq_ / "doa_groundtruth.txt", labels);
  ExpectErrorContaining<InputError>(
      [&] { Sequence::Open(seq_); },
      {(seq_ / "doa_groundtruth.txt").string() + ": source_id 7 (first at t = ",
       " s) is no object of objects.yaml (ids 1, 2)"});
}

TEST_F(DamagedSequence, EmptyGroundTruth) {
  std::ofstream(seq_ / "groundtruth.txt") << "# timestamp tx ty tz qx qy qz qw\n";
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {(seq_ / "groundtruth.txt").string() + ": no poses"});
}

TEST_F(DamagedSequence, ImageSizeDiffersFromCalibration) {
  Calibration c = ReadCalibration(seq_ / "calibration.yaml");
  c.camera.width = 640;
  WriteCalibration(seq_ / "calibration.yaml", c);
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"is 64x48 but the calibration (calibration.yaml) says 640x48"});
}

// Open decodes the first image of each list; a later one of another size fails when it is
// loaded, naming that file.
TEST_F(DamagedSequence, LaterImageOfAnotherSize) {
  const Sequence seq = Sequence::Open(seq_);
  const cv::Mat small(24, 32, CV_16UC1, cv::Scalar(1000));
  const auto depth = seq_ / seq.Frames()[2].depth_path;
  ASSERT_TRUE(cv::imwrite(depth.string(), small));
  const auto rgb = seq_ / seq.Frames()[1].rgb_path;
  ASSERT_TRUE(cv::imwrite(rgb.string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3))));
  const auto mask = seq_ / seq.MaskList()[2].path;
  ASSERT_TRUE(cv::imwrite(mask.string(), small));
  const Sequence reopened = Sequence::Open(seq_);
  EXPECT_EQ(reopened.LoadDepth_m(1).size(), cv::Size(64, 48));
  ExpectErrorContaining<InputError>([&] { reopened.LoadDepth_m(2); },
                                    {depth.string(), "is 32x24 but the calibration (calibration.yaml) says 64x48"});
  ExpectErrorContaining<InputError>([&] { reopened.LoadRgb(1); }, {rgb.string(), "is 32x24"});
  ExpectErrorContaining<InputError>([&] { reopened.LoadMaskNear(seq.MaskList()[2].t_s); }, {mask.string(), "is 32x24"});
}

TEST_F(DamagedSequence, UnknownKeyInSequenceYaml) {
  std::ofstream(seq_ / "sequence.yaml", std::ios::app) << "durattion_s: 3\n";
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"sequence.yaml:", "unknown key 'durattion_s'"});
}

TEST_F(DamagedSequence, ObjectWithoutTrajectory) {
  std::filesystem::remove(seq_ / "objects" / "2.txt");
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"objects.yaml", "object 2 has no trajectory file"});
}

TEST_F(DamagedSequence, WrongFormatVersion) {
  std::ofstream(seq_ / "sequence.yaml") << "format: doaslam-sequence\nversion: 2\n";
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"sequence.yaml:2: version: this program reads format version 1"});
}

TEST(Sequence, NotAFolderOrNoLists) {
  TempDir tmp;
  ExpectErrorContaining<IoError>([&] { Sequence::Open(tmp.Path() / "nothing"); }, {"does not exist"});
  ExpectErrorContaining<InputError>([&] { Sequence::Open(tmp.Path()); }, {"has no rgb.txt"});
}

}  // namespace
}  // namespace doaslam::dataset
