// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam doa` as a user runs it: outputs of a synthetic recording, methods, and bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "support/free_field_synth.hpp"
#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"

namespace {

using doaslam::testing::CliRun;
using doaslam::testing::Contains;
constexpr auto Doaslam = doaslam::testing::RunDoaslam;

std::vector<std::string> Lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A 3 s recording of one talker at 60 deg (after 0.5 s of noise) at sample_rate_hz.
std::filesystem::path WriteTalker(const doaslam::testing::TempDir& tmp, const std::string& name,
                                  double sample_rate_hz, int channels = 7) {
  const auto n = static_cast<Eigen::Index>(3.0 * sample_rate_hz);
  const auto s = doaslam::test::TurnTakingNoise(1, n, sample_rate_hz, 0.5, 2)[0];
  const double az = doaslam::test::Deg(60.0);
  doaslam::AudioSignal audio{.sample_rate_hz = sample_rate_hz};
  audio.samples = 0.1f * doaslam::test::SynthesizeFreeField(doaslam::AzureKinectArray(),
                                                            {{[az](double) { return az; }, s}},
                                                            sample_rate_hz, 20.0, 3)
                             .topRows(channels);
  const auto file = tmp.Path() / name;
  doaslam::dataset::WriteWav(file, audio);
  return file;
}

// Fraction of doa.txt detections within 5 deg of 60 deg; the file starts with its header and
// every other line has three numbers.
double FractionNear60(const std::filesystem::path& file, std::size_t* count) {
  auto lines = Lines(file);
  EXPECT_FALSE(lines.empty());
  if (lines.empty()) return 0.0;
  EXPECT_EQ(lines.front(), "# timestamp_s azimuth_deg weight");
  lines.erase(lines.begin());
  *count = lines.size();
  int near = 0;
  for (const auto& line : lines) {
    std::istringstream in(line);
    double t_s = 0, az_deg = 0, weight = 0;
    std::string rest;
    EXPECT_TRUE(in >> t_s >> az_deg >> weight) << line;
    EXPECT_FALSE(in >> rest) << line;
    EXPECT_GT(weight, 0.0);
    near += std::abs(az_deg - 60.0) <= 5.0 ? 1 : 0;
  }
  return lines.empty() ? 0.0 : static_cast<double>(near) / static_cast<double>(lines.size());
}

TEST(DoaCli, WavAt16kAnd48kFindsTheTalker) {
  doaslam::testing::TempDir tmp;
  for (double rate : {16000.0, 48000.0}) {
    const auto wav = WriteTalker(tmp, "talker.wav", rate);
    const auto out = tmp.Path() / "doa.txt";
    const auto weights = tmp.Path() / "weights.csv";
    const CliRun run = Doaslam("doa --wav " + wav.string() + " -o " + out.string() + " --weights " +
                               weights.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(Contains(run.output, "dprtf: 374 frames")) << run.output;
    std::size_t count = 0;
    EXPECT_GE(FractionNear60(out, &count), 0.95) << "rate " << rate;
    EXPECT_GT(count, 150u);
    const auto rows = Lines(weights);
    ASSERT_EQ(rows.size(), 375u);  // header + (48000 - 256) / 128 + 1 frames
    EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), ','), 72);
    EXPECT_EQ(rows[0].substr(0, 16), "timestamp_s,-175");
    EXPECT_TRUE(Contains(rows[0], ",-5,0,5,")) << "the candidate on the axis is 0: " << rows[0];
    EXPECT_EQ(rows[1].substr(0, 6), "0.008,");  // centre of the first 256-sample frame
    EXPECT_FALSE(std::filesystem::exists(out.string() + ".tmp"));
  }
}

// A source that never pauses (white noise at 60 deg from 0.5 s to 8 s, like a driving robot's
// motor): with the speech thresholds the minimum statistics take it for noise once their 2.8 s
// window has filled; --sources robots keeps it.
TEST(DoaCli, RobotSourcesKeepAStationarySource) {
  doaslam::testing::TempDir tmp;
  constexpr double kFs = 16000.0;
  const auto n = static_cast<Eigen::Index>(8.0 * kFs);
  std::mt19937 rng(4);
  std::normal_distribution<float> gauss;
  Eigen::VectorXf s = Eigen::VectorXf::Zero(n);
  for (Eigen::Index i = static_cast<Eigen::Index>(0.5 * kFs); i < n; ++i) s[i] = gauss(rng);
  const double az = doaslam::test::Deg(60.0);
  doaslam::AudioSignal audio{.sample_rate_hz = kFs};
  audio.samples = 0.1f * doaslam::test::SynthesizeFreeField(
                             doaslam::AzureKinectArray(), {{[az](double) { return az; }, s}}, kFs,
                             20.0, 3);
  const auto wav = tmp.Path() / "motor.wav";
  doaslam::dataset::WriteWav(wav, audio);
  const auto late_share = [&](const std::string& sources, const std::string& extra = "") {
    const auto out = tmp.Path() / (sources + (extra.empty() ? "" : "_other_update") + ".txt");
    const CliRun run = Doaslam("doa --wav " + wav.string() + " --sources " + sources + extra +
                               " -o " + out.string());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    int near = 0;
    for (const auto& line : Lines(out)) {
      std::istringstream in(line);
      double t_s = 0, az_deg = 0;
      in >> t_s >> az_deg;
      near += t_s >= 5.0 && std::abs(az_deg - 60.0) <= 5.0 ? 1 : 0;
    }
    return near / (3.0 * 125.0);  // frames from 5 s to 8 s
  };
  const double speech = late_share("speech"), robots = late_share("robots");
  std::printf("frames 5-8 s with the source: speech %.2f, robots %.2f\n", speech, robots);
  EXPECT_LE(speech, 0.1);
  EXPECT_GE(robots, 0.9);
  const CliRun run = Doaslam("doa --wav " + wav.string() + " --sources drones");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--sources 'drones': expected speech or robots")) << run.output;
  // robots use the bin-level EM; --update chooses another rule, which also keeps one source
  EXPECT_GE(late_share("robots", " --update eg"), 0.9);
  EXPECT_NE(Lines(tmp.Path() / "robots.txt"), Lines(tmp.Path() / "robots_other_update.txt"));
  const CliRun bad = Doaslam("doa --wav " + wav.string() + " --update vem");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.output, "--update: unknown CGMM update 'vem' (known: eg, recursive-em, bin-em)"))
      << bad.output;
}

TEST(DoaCli, BaselineMethodsAndBand) {
  doaslam::testing::TempDir tmp;
  const auto wav = WriteTalker(tmp, "talker.wav", 16000.0);
  for (const std::string method : {"srp-phat", "gcc-phat", "music", "normmusic"}) {
    const auto out = tmp.Path() / (method + ".txt");
    const CliRun run = Doaslam("doa --wav " + wav.string() + " --method " + method +
                               " --bins 4:40 -o " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::size_t count = 0;
    EXPECT_GE(FractionNear60(out, &count), 0.6) << method;
    EXPECT_GT(count, 150u) << method;  // one peak per frame once the talker speaks (2.5 of 3 s)
  }
}

TEST(DoaCli, SequenceUsesAudioStartAndCalibration) {
  doaslam::testing::TempDir tmp;
  doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(30, 2),
                                   tmp.Path() / "seq");
  const auto weights = tmp.Path() / "w.csv";
  const CliRun run = Doaslam("doa " + (tmp.Path() / "seq").string() + " -o " +
                             (tmp.Path() / "doa.txt").string() + " --weights " + weights.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto rows = Lines(weights);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_NEAR(std::stod(rows[1].substr(0, rows[1].find(','))), 999.9955, 1e-9);  // audio start 999.9875 s + 8 ms
  // the sequence's calibration gives the array: a --geometry as well is refused, not ignored
  const CliRun both = Doaslam("doa " + (tmp.Path() / "seq").string() + " --geometry azure-kinect -o " +
                              (tmp.Path() / "doa2.txt").string());
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(Contains(both.output, "--geometry azure-kinect: a sequence's calibration.yaml gives the array"))
      << both.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.Path() / "doa2.txt"));
}

// `eval doa --matches` never writes over its inputs: the ground truth, the estimate, or any file
// of the sequence folder given as GT. The refused file keeps its content.
TEST(DoaCli, EvalDoaMatchesNeverWriteOverAnInput) {
  doaslam::testing::TempDir tmp;
  const auto seq = tmp.Path() / "seq";
  doaslam::testing::WriteSynthetic(doaslam::testing::MakeSyntheticSequence(30, 2), seq);
  const auto est = tmp.Path() / "doa.txt";
  ASSERT_EQ(Doaslam("doa " + seq.string() + " -o " + est.string()).exit_code, 0);
  const std::string gt_before = doaslam::dataset::ReadTextFile(seq / "doa_groundtruth.txt");
  const std::string est_before = doaslam::dataset::ReadTextFile(est);

  CliRun run = Doaslam("eval doa " + seq.string() + " " + est.string() + " --matches " +
                       (seq / "doa_groundtruth.txt").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--matches " + (seq / "doa_groundtruth.txt").string() +
                                       ": would write over the input sequence"))
      << run.output;
  run = Doaslam("eval doa " + (seq / "doa_groundtruth.txt").string() + " " + est.string() +
                " --matches " + est.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--matches " + est.string() + ": would write over the input '" +
                                       est.string() + "'"))
      << run.output;
  EXPECT_EQ(doaslam::dataset::ReadTextFile(seq / "doa_groundtruth.txt"), gt_before);
  EXPECT_EQ(doaslam::dataset::ReadTextFile(est), est_before);
}

TEST(DoaCli, BadInputExitsWith2AndSaysWhy) {
  doaslam::testing::TempDir tmp;
  const auto four = WriteTalker(tmp, "four.wav", 16000.0, 4);
  CliRun run = Doaslam("doa --wav " + four.string() + " -o " + (tmp.Path() / "o.txt").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(
      Contains(run.output, "has 4 channels but the geometry 'azure-kinect' has 7 microphones"))
      << run.output;

  const auto mono =
      tmp.Write("mono.yaml", "array:\n  name: mono\n  mic_positions_m:\n    - [0, 0, 0]\n");
  run = Doaslam("doa --wav " + four.string() + " --geometry " + mono.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, mono.string() + ":2: array: ArrayGeometry 'mono' has 1 microphone(s); at least 2 are needed")) << run.output;

  const auto empty = tmp.Write("empty.wav", "");
  run = Doaslam("doa --wav " + empty.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "cannot read sound file '" + empty.string() + "'")) << run.output;

  run = Doaslam("doa --wav " + four.string() + " --bins 0:63");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "--bins 0:63: need 1 <= LO <= HI <= 127 (never DC or Nyquist)")) << run.output;
  run = Doaslam("doa --wav " + four.string() + " --method beamformer");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "unknown DOA method 'beamformer'")) << run.output;
  run = Doaslam("doa");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "either a sequence folder SEQ or --wav")) << run.output;
}

}  // namespace
