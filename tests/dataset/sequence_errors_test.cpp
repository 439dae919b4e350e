// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Opening a damaged sequence fails with a message naming the file and the rule.
#include <fstream>

#include <sndfile.h>

#include <gtest/gtest.h>

#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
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

TEST_F(DamagedSequence, ImageSizeDiffersFromCalibration) {
  Calibration c = ReadCalibration(seq_ / "calibration.yaml");
  c.camera.width = 640;
  WriteCalibration(seq_ / "calibration.yaml", c);
  ExpectErrorContaining<InputError>([&] { Sequence::Open(seq_); },
                                    {"is 64x48 but the calibration (calibration.yaml) says 640x48"});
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
