// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Each bad line of a TUM-style text file is reported with file, line and what was expected.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/doa_weights.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::TempDir;

constexpr const char* kPose = "1.0 0 0 0 0 0 0 1\n";

struct BadCase {
  std::string name;
  std::string file;     // file name to write
  std::string content;  // file content
  std::string message;  // expected substring after "<file>:"
};

// gtest prints this in test names instead of the bytes of the struct
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

void Parse(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  if (name == "groundtruth.txt") {
    ReadTumTrajectory(path);
  } else if (name == "doa_groundtruth.txt") {
    ReadDoaGroundTruth(path);
  } else if (name == "audio.txt") {
    ReadAudioStamp(path);
  } else if (name == "weights.csv") {
    ReadDoaWeightTable(path);
  } else {
    ReadTumList(path);
  }
}

class BadTextTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadTextTest, NamesFileLineAndRule) {
  const BadCase& c = GetParam();
  TempDir dir;
  const auto path = dir.Write(c.file, c.content);
  ExpectErrorContaining<InputError>([&] { Parse(path); }, {path.string() + ":" + c.message});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadTextTest,
    ::testing::Values(
        BadCase{"seven_numbers", "groundtruth.txt",
                std::string("# header\n") + kPose + "2.0 0 0 0 0 0 1\n",
                "3: expected 8 numbers, got 7"},
        BadCase{"nan", "groundtruth.txt", std::string(kPose) + "2.0 nan 0 0 0 0 0 1\n",
                "2: field 2: expected a finite number, got 'nan'"},
        BadCase{"inf", "groundtruth.txt", std::string(kPose) + "2.0 0 inf 0 0 0 0 1\n",
                "2: field 3: expected a finite number, got 'inf'"},
        BadCase{"word", "groundtruth.txt", "1.0 0 0 zero 0 0 0 1\n",
                "1: field 4: expected a number, got 'zero'"},
        BadCase{"quaternion_norm", "groundtruth.txt", "1.0 0 0 0 0 0 0 1.002\n",
                "1: quaternion norm is 1.002"},
        BadCase{"non_monotonic_pose", "groundtruth.txt", std::string(kPose) + kPose,
                "2: timestamp 1 is not after the previous one"},
        BadCase{"list_fields", "rgb.txt", "1.0 rgb/1.png extra\n",
                "1: expected 'timestamp path', got 3 field(s)"},
        BadCase{"list_order", "rgb.txt", "2.0 rgb/2.png\n1.0 rgb/1.png\n",
                "2: timestamp 1 is not after the previous one"},
        BadCase{"list_stamp", "depth.txt", "# c\n\nabc depth/1.png\n",
                "3: timestamp: expected a number, got 'abc'"},
        BadCase{"doa_azimuth", "doa_groundtruth.txt", "0.1 1 -180 0 2\n",
                "1: azimuth_deg -180 is outside (-180, 180]"},
        BadCase{"doa_id", "doa_groundtruth.txt", "0.1 1.5 10 0 2\n",
                "1: source_id: expected an integer, got '1.5'"},
        BadCase{"doa_twice", "doa_groundtruth.txt", "0.1 1 10 0 2\n0.1 1 12 0 2\n",
                "2: source 1 appears twice at the same timestamp"},
        BadCase{"doa_order", "doa_groundtruth.txt", "0.2 1 10 0 2\n0.1 1 12 0 2\n",
                "2: timestamp 0.1 is not at or after the previous one"},
        BadCase{"doa_range", "doa_groundtruth.txt", "0.1 1 10 0 0\n", "1: range_m 0 must be > 0"},
        BadCase{"audio_rate", "audio.txt", "# c\n0.0 -16000\n", "2: sample_rate_hz must be > 0"},
        BadCase{"audio_fields", "audio.txt", "0.0\n", "1: expected 2 numbers, got 1"},
        BadCase{"weights_header", "weights.csv", "0.1,0.5,0.5,0.5\n",
                "1: expected the header 'timestamp_s,<azimuth_deg>,...' of a DOA weight map"},
        BadCase{"weights_azimuth", "weights.csv", "timestamp_s,-90,x,90\n",
                "1: azimuth of column 3: expected a number, got 'x'"},
        BadCase{"weights_columns", "weights.csv", "timestamp_s,0,90\n",
                "1: expected at least 3 azimuth columns, got 2"},
        BadCase{"weights_row", "weights.csv", "timestamp_s,-90,0,90\n0.1,0.2,0.3\n",
                "2: expected 4 numbers, got 3"},
        BadCase{"weights_negative", "weights.csv", "timestamp_s,-90,0,90\n0.1,0.2,-0.3,0.5\n",
                "2: weight of column 3 is -0.3; weights must be >= 0"},
        BadCase{"weights_order", "weights.csv", "timestamp_s,-90,0,90\n0.2,0,0,1\n\n0.2,0,0,1\n",
                "4: timestamp 0.2 is not after the previous one"}),
    [](const auto& info) { return info.param.name; });

TEST(TextParsers, AcceptTumSeparatorsCommentsAndCrLf) {
  TempDir dir;
  const auto gt = dir.Write("groundtruth.txt",
                            "# ground truth\r\n1.5,1,2,3,0,0,0,1\r\n\r\n2.5\t1 2 3 0 0 0.7071068 0.7071068\n");
  const Trajectory trajectory = ReadTumTrajectory(gt);
  ASSERT_EQ(trajectory.size(), 2u);
  EXPECT_EQ(trajectory[0].t_s, 1.5);
  EXPECT_TRUE(trajectory[0].world_from_body.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // a quarter turn about z maps x to y
  EXPECT_TRUE((trajectory[1].world_from_body.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-6));
}

TEST(DoaWeightTable, RoundTripsBitForBit) {
  TempDir dir;
  DoaWeightTable table;
  for (int i = 0; i < 72; ++i) table.azimuth_deg.push_back(-175.0 + 5.0 * i);
  for (int j = 0; j < 40; ++j) table.t_s.push_back(1305031102.175304 + 0.008 * j);
  table.weights = Eigen::MatrixXf::Random(72, 40).cwiseAbs() / 7.0f;
  table.weights(3, 5) = 1e-30f;
  table.weights(4, 5) = 0.0f;
  const auto file = dir.Path() / "w.csv";
  WriteDoaWeightTable(file, table);
  ASSERT_TRUE(IsDoaWeightTable(file));
  const DoaWeightTable back = ReadDoaWeightTable(file);
  EXPECT_EQ(back.azimuth_deg, table.azimuth_deg);
  EXPECT_EQ(back.t_s, table.t_s);
  ASSERT_EQ(back.weights.rows(), 72);
  ASSERT_EQ(back.weights.cols(), 40);
  EXPECT_TRUE((back.weights.array() == table.weights.array()).all());

  // Windows line ends read the same, and errors keep their line numbers
  const auto crlf = dir.Write("crlf.csv", "timestamp_s,-90,0,90\r\n0.1,0.2,0.5,0.3\r\n0.2,0.1,0.6,0.3\r\n");
  const DoaWeightTable small = ReadDoaWeightTable(crlf);
  EXPECT_EQ(small.azimuth_deg, (std::vector<double>{-90, 0, 90}));
  EXPECT_EQ(small.t_s, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(small.weights(1, 1), 0.6f);
  const auto bad = dir.Write("bad.csv", "timestamp_s,-90,0,90\r\n0.1,0.2,0.5,0.3\r\n0.2,0.1,-0.6,0.3\r\n");
  ExpectErrorContaining<InputError>([&] { ReadDoaWeightTable(bad); },
                                    {bad.string() + ":3: weight of column 3 is -0.6"});

  const auto doa = dir.Path() / "doa.txt";
  WriteDoaEstimates(doa, {{0.1, 10.0, 0.2}});
  EXPECT_FALSE(IsDoaWeightTable(doa));
}

TEST(DoaWeightTable, BuilderStacksFramesAsColumnsInDegrees) {
  // the candidate at 0 comes out of a grid as a rounding residue; the table keeps 0
  Eigen::VectorXd azimuth_rad(3);
  azimuth_rad << -std::numbers::pi / 2, -1e-17, 5.0 * std::numbers::pi / 180.0;
  DoaWeightTableBuilder builder(azimuth_rad);
  builder.Add(0.008, Eigen::Vector3f(0.1f, 0.7f, 0.2f));
  builder.Add(0.016, Eigen::Vector3f(0.3f, 0.3f, 0.4f));
  const DoaWeightTable table = builder.Build();
  EXPECT_EQ(table.azimuth_deg, (std::vector<double>{-90.0, 0.0, 5.0}));
  EXPECT_FALSE(std::signbit(table.azimuth_deg[1]));
  EXPECT_EQ(table.t_s, (std::vector<double>{0.008, 0.016}));
  ASSERT_EQ(table.weights.rows(), 3);
  ASSERT_EQ(table.weights.cols(), 2);
  EXPECT_EQ(table.weights(1, 0), 0.7f);
  EXPECT_EQ(table.weights(2, 1), 0.4f);
}

TEST(TextParsers, MissingFileIsAnIoError) {
  TempDir dir;
  ExpectErrorContaining<IoError>([&] { ReadTumList(dir.Path() / "rgb.txt"); },
                                 {"rgb.txt", "does the file exist?"});
}

}  // namespace
}  // namespace doaslam::dataset
