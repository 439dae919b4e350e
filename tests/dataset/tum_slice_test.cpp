// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The real TUM fr1/xyz slice loads unchanged as a sequence.
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "doaslam/dataset/sequence.hpp"
#include "support/reference_association.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::kTumSlice;
using doaslam::testing::ReferenceAssociate;

// Timestamps of a TUM list, read here independently of the library's parser.
std::vector<double> StampsOf(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<double> t;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    t.push_back(std::stod(line.substr(0, line.find(' '))));
  }
  return t;
}

TEST(TumSlice, LoadsWithTumAssociationAndFreiburg1Intrinsics) {
  ASSERT_TRUE(std::filesystem::is_directory(kTumSlice)) << "run the tests from the repository root";
  const Sequence seq = Sequence::Open(kTumSlice);
  EXPECT_FALSE(seq.Info().has_value());
  EXPECT_EQ(seq.GetCalibration().camera.fx, 517.3);
  EXPECT_EQ(seq.GetCalibration().depth_scale, 5000.0);
  EXPECT_EQ(seq.RgbList().size(), 120u);
  EXPECT_EQ(seq.DepthList().size(), 121u);
  ASSERT_TRUE(seq.GroundTruth().has_value());
  EXPECT_EQ(seq.GroundTruth()->size(), 497u);
  EXPECT_FALSE(seq.HasAudio());

  // the benchmark's rule, brute force, on timestamps read independently of the library
  const auto rgb = StampsOf(kTumSlice / "rgb.txt");
  const auto depth = StampsOf(kTumSlice / "depth.txt");
  const std::vector<IndexPair> expected = ReferenceAssociate(rgb, depth, 0.02, 0.0);
  ASSERT_EQ(seq.Frames().size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(seq.Frames()[k].rgb_t_s, rgb[expected[k].first]) << "frame " << k;
    EXPECT_EQ(seq.Frames()[k].depth_t_s, depth[expected[k].second]) << "frame " << k;
  }
}

TEST(TumSlice, DepthInMetresIsValueOver5000) {
  const Sequence seq = Sequence::Open(kTumSlice);
  const cv::Mat raw = cv::imread((kTumSlice / seq.Frames()[10].depth_path).string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth_m = seq.LoadDepth_m(10);
  ASSERT_EQ(raw.type(), CV_16UC1);
  ASSERT_EQ(depth_m.type(), CV_32FC1);
  int valid = 0;
  for (int r = 0; r < raw.rows; r += 7) {
    for (int c = 0; c < raw.cols; c += 7) {
      const auto v = raw.at<std::uint16_t>(r, c);
      EXPECT_FLOAT_EQ(depth_m.at<float>(r, c), static_cast<float>(v / 5000.0));
      valid += v > 0;
    }
  }
  EXPECT_GT(valid, 1000);  // the scene is a desk about 1 m away: most pixels have depth
  EXPECT_EQ(seq.LoadRgb(10).type(), CV_8UC3);
}

// The outputs a run may not write to: the format's files and the image folders, however the path
// is spelled; anything else in or beside the folder is free.
TEST(TumSlice, OwnsItsFilesAndImageFoldersOnly) {
  const Sequence seq = Sequence::Open(kTumSlice);
  EXPECT_TRUE(seq.Owns(kTumSlice / "groundtruth.txt"));
  EXPECT_TRUE(seq.Owns(kTumSlice / "rgb" / ".." / "depth.txt"));
  EXPECT_TRUE(seq.Owns(kTumSlice / "calibration.yaml"));  // absent here, still the format's name
  EXPECT_TRUE(seq.Owns(kTumSlice / "rgb"));
  EXPECT_TRUE(seq.Owns(kTumSlice / "depth" / "masks"));
  EXPECT_TRUE(seq.Owns(std::filesystem::absolute(kTumSlice) / "rgb" / "1305031102.175304.png"));
  EXPECT_FALSE(seq.Owns(kTumSlice / "traj.txt"));
  EXPECT_FALSE(seq.Owns(kTumSlice / "masks"));
  EXPECT_FALSE(seq.Owns(kTumSlice / "rgbx"));  // a sibling named like a folder of images
  EXPECT_FALSE(seq.Owns(kTumSlice.parent_path() / "groundtruth.txt"));
  // the same folder through a symbolic link
  const doaslam::testing::TempDir tmp;
  std::filesystem::create_directory_symlink(std::filesystem::absolute(kTumSlice), tmp.Path() / "link");
  EXPECT_TRUE(seq.Owns(tmp.Path() / "link" / "rgb.txt"));
  EXPECT_TRUE(seq.Owns(tmp.Path() / "link" / "depth" / "new.png"));
  EXPECT_FALSE(seq.Owns(tmp.Path() / "link" / "vo.txt"));
}

}  // namespace
}  // namespace doaslam::dataset
