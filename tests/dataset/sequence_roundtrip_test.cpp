// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include <string>

#include <gtest/gtest.h>

#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::MakeSyntheticSequence;
using doaslam::testing::TempDir;
using doaslam::testing::WriteSynthetic;

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

void ExpectSamePoses(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_s, b[i].t_s);
    EXPECT_EQ(a[i].world_from_body.translation(), b[i].world_from_body.translation());
    // quaternions are stored exactly; the rotation matrix rebuilt from them agrees to rounding
    EXPECT_TRUE(a[i].world_from_body.linear().isApprox(b[i].world_from_body.linear(), 1e-15));
  }
}

// Everything written comes back: images bit-exact (PNG is lossless), float audio bit-exact, text
// numbers exact (round-trip decimal form).
TEST(SequenceRoundTrip, EveryFileTypeComesBackExactly) {
  TempDir tmp;
  const auto s = MakeSyntheticSequence(12, 5);
  WriteSynthetic(s, tmp.Path() / "seq");
  const Sequence seq = Sequence::Open(tmp.Path() / "seq");

  ASSERT_TRUE(seq.Info().has_value());
  EXPECT_EQ(*seq.Info(), s.info);
  EXPECT_EQ(seq.CalibrationSource(), "calibration.yaml");
  EXPECT_EQ(seq.GetCalibration().camera, s.calibration.camera);
  EXPECT_TRUE(seq.Warnings().empty());

  ASSERT_EQ(seq.Frames().size(), s.frame_t_s.size());
  for (std::size_t i = 0; i < s.frame_t_s.size(); ++i) {
    EXPECT_EQ(seq.Frames()[i].rgb_t_s, s.frame_t_s[i]);
    EXPECT_EQ(seq.Frames()[i].depth_t_s, s.frame_t_s[i] + 0.004);
    EXPECT_TRUE(SameImage(seq.LoadRgb(i), s.rgb[i])) << "rgb " << i;
    const cv::Mat depth_m = seq.LoadDepth_m(i);
    EXPECT_TRUE(SameImage(MetresToDepth(depth_m, seq.GetCalibration().depth_scale), s.depth[i]));
    EXPECT_FLOAT_EQ(depth_m.at<float>(3, 4), s.depth[i].at<std::uint16_t>(3, 4) / 5000.0f);
    EXPECT_TRUE(SameImage(seq.LoadMaskNear(s.frame_t_s[i]), s.mask[i])) << "mask " << i;
  }
  EXPECT_TRUE(seq.LoadMaskNear(0.0).empty());

  ASSERT_TRUE(seq.GroundTruth().has_value());
  ExpectSamePoses(*seq.GroundTruth(), s.groundtruth);

  ASSERT_TRUE(seq.HasAudio());
  EXPECT_EQ(seq.AudioStart()->t_first_sample_s, s.audio_start_s);
  const AudioSignal audio = seq.LoadAudio();
  EXPECT_EQ(audio.sample_rate_hz, 16000.0);
  EXPECT_EQ(audio.samples, s.audio.samples);

  ASSERT_TRUE(seq.DoaGroundTruth().has_value());
  EXPECT_EQ(*seq.DoaGroundTruth(), s.doa);
  EXPECT_EQ(seq.Objects(), s.objects);
  for (const auto& o : s.objects) ExpectSamePoses(seq.ObjectTrajectories().at(o.id), s.object_poses.at(o.id));
}

TEST(SequenceWriter, RefusesToOverwriteWithoutForce) {
  TempDir tmp;
  const auto s = MakeSyntheticSequence(2, 1);
  WriteSynthetic(s, tmp.Path() / "seq");
  ExpectErrorContaining<IoError>([&] { WriteSynthetic(s, tmp.Path() / "seq"); },
                                 {"already exists", "--force"});
  const auto s2 = MakeSyntheticSequence(3, 2);
  WriteSynthetic(s2, tmp.Path() / "seq", /*overwrite=*/true);
  EXPECT_EQ(Sequence::Open(tmp.Path() / "seq").Frames().size(), 3u);
}

// A writer that never commits (an interrupted run) leaves nothing behind that looks like a sequence.
TEST(SequenceWriter, InterruptedWriteLeavesNoSequence) {
  TempDir tmp;
  const auto s = MakeSyntheticSequence(2, 1);
  {
    SequenceWriter writer(tmp.Path() / "seq", false);
    writer.AddRgb(s.frame_t_s[0], s.rgb[0]);
    ExpectErrorContaining<InputError>([&] { writer.AddRgb(s.frame_t_s[0], s.rgb[0]); },
                                      {"rgb image at t = " + std::to_string(s.frame_t_s[0]),
                                       "timestamps must be finite and strictly increasing"});
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.Path() / "seq"));
  EXPECT_TRUE(std::filesystem::is_empty(tmp.Path()));
}

TEST(SequenceWriter, MissingParentFolderIsNamed) {
  TempDir tmp;
  ExpectErrorContaining<IoError>([&] { SequenceWriter w(tmp.Path() / "no" / "seq", false); },
                                 {"does not exist", (tmp.Path() / "no").string()});
}

// Every file writer goes through WriteAtomically: a folder where the file should go is named as
// such, and the folder is left as it was.
TEST(WriteTextFile, AFolderAtThePathIsNamed) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.Path() / "out.txt");
  ExpectErrorContaining<IoError>([&] { WriteTextFile(tmp.Path() / "out.txt", "x\n"); },
                                 {"cannot write '" + (tmp.Path() / "out.txt").string() +
                                  "': it is a folder, not a file"});
  EXPECT_TRUE(std::filesystem::is_empty(tmp.Path() / "out.txt"));
  EXPECT_FALSE(std::filesystem::exists(tmp.Path() / "out.txt.tmp"));
}

}  // namespace
}  // namespace doaslam::dataset
