// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Randomised-input test of every text and YAML parser: seeded mutations of valid files must either
// parse or throw doaslam::Error; never crash, hang or throw anything else. The sanitizer build runs
// it under ASan+UBSan. Each parser gets a fixed mutation stream, capped by a time budget.
#include <functional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/objects.hpp"
#include "doaslam/dataset/sequence_info.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "doaslam/error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::dataset {
namespace {

// the same mutations on every machine, so a failure found once is found again
constexpr int kIterations = 1000;

const char* const kTokens[] = {"nan", "-inf", "1e308", "-0", "#", "\n", ",", "\t", "  ", "[", "]",
                               "{", "}", ":", "- ", "\"", "'", "1e-320", "999999999999999999999",
                               "0x1p3", "+", "true", "~", "&a", "*a", "!!binary", "\r", "\xff"};

std::string Mutate(std::string s, std::mt19937& rng) {
  std::uniform_int_distribution<int> op(0, 5), count(1, 4);
  for (int n = count(rng); n > 0; --n) {
    const std::size_t pos = s.empty() ? 0 : std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
    switch (op(rng)) {
      case 0: if (!s.empty()) s.erase(pos, 1 + rng() % 8); break;
      case 1: s.insert(pos, kTokens[rng() % std::size(kTokens)]); break;
      case 2: if (!s.empty()) s[pos] = static_cast<char>(rng() % 256); break;
      case 3: s.insert(pos, s.substr(pos, rng() % 40)); break;
      case 4: s.resize(pos); break;
      default: s.insert(pos, std::to_string(static_cast<int>(rng() % 2000) - 1000)); break;
    }
  }
  return s;
}

struct FuzzTarget {
  std::string name;      // file name the parser sees
  std::string seed_text; // a valid file
  std::function<void(const std::filesystem::path&)> parse;
};

// gtest prints this in test names instead of the bytes of the struct
void PrintTo(const FuzzTarget& c, std::ostream* os) { *os << c.name; }

class ParserFuzz : public ::testing::TestWithParam<FuzzTarget> {};

TEST_P(ParserFuzz, OnlyDoaslamErrors) {
  const auto& target = GetParam();
  doaslam::testing::TempDir dir;
  const auto file = dir.Write(target.name, target.seed_text);
  ASSERT_NO_THROW(target.parse(file)) << "the seed input must be valid";
  std::mt19937 rng(12345);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < kIterations; ++i) {
    const std::string input = Mutate(target.seed_text, rng);
    dir.Write(target.name, input);
    try {
      target.parse(file);
      ++accepted;
    } catch (const doaslam::Error&) {
      ++rejected;
    } catch (const std::exception& e) {
      FAIL() << "non-doaslam exception '" << e.what() << "' on input:\n" << input;
    }
  }
  EXPECT_GT(rejected, 0);
  RecordProperty("accepted", accepted);
  RecordProperty("rejected", rejected);
}

INSTANTIATE_TEST_SUITE_P(
    Parsers, ParserFuzz,
    ::testing::Values(
        FuzzTarget{"groundtruth.txt",
                   "# timestamp tx ty tz qx qy qz qw\n1.0 0.1 0.2 0.3 0 0 0 1\n"
                   "1.01 0.1 0.2 0.3 0 0 0.7071068 0.7071068\n",
                   [](const auto& f) { ReadTumTrajectory(f); }},
        FuzzTarget{"rgb.txt", "# color images\n1.0 rgb/1.png\n1.033 rgb/1.033.png\n",
                   [](const auto& f) { ReadTumList(f); }},
        FuzzTarget{"doa_groundtruth.txt", "0.008 1 45 0 2.5\n0.008 2 -90 10 1\n0.016 1 46 0 2.5\n",
                   [](const auto& f) { ReadDoaGroundTruth(f); }},
        FuzzTarget{"audio.txt", "# t sr\n12.5 16000\n", [](const auto& f) { ReadAudioStamp(f); }},
        FuzzTarget{"calibration.yaml",
                   "camera:\n  width: 640\n  height: 480\n  fx: 525\n  fy: 525\n  cx: 319.5\n"
                   "  cy: 239.5\n  distortion: [0, 0, 0, 0, 0]\n  depth_scale: 5000\n"
                   "audio: {sample_rate_hz: 16000, channels: 2}\narray:\n  name: pair\n"
                   "  mic_positions_m:\n    - [0, 0.05, 0]\n    - [0, -0.05, 0]\n"
                   "T_cam_array: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n",
                   [](const auto& f) { ReadCalibration(f); }},
        FuzzTarget{"sequence.yaml",
                   "format: doaslam-sequence\nversion: 1\nname: \"x\"\nduration_s: 2\n"
                   "origin: simulated\ngenerator: {scenario: mo1, seed: 3, doaslam_version: \"0.1\"}\n",
                   [](const auto& f) { ReadSequenceInfo(f); }},
        FuzzTarget{"objects.yaml",
                   "objects:\n  - id: 1\n    kind: agv\n    size_m: [1, 0.6, 0.4]\n    emits_sound: true\n",
                   [](const auto& f) { ReadObjects(f); }}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& c : n) if (c == '.') c = '_';
      return n;
    });

}  // namespace
}  // namespace doaslam::dataset
