// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam bench` as a user runs it: the measurements of a synthetic sequence (counts and rates
// derived from the data, never timings), a sequence without audio, and bad input (exit code 2).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "doaslam/version.hpp"
#include "support/cli_run.hpp"
#include "support/synthetic_sequence.hpp"
#include "support/temp_dir.hpp"
#include "support/tum_slice.hpp"

namespace doaslam {
namespace {

using nlohmann::json;
using testing::CliRun;
using testing::Contains;
using testing::kTumSlice;
constexpr auto Doaslam = testing::RunDoaslam;

json ReadJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

void ExpectFinitePositive(const json& section, std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    ASSERT_TRUE(section.contains(key)) << key << " missing in " << section.dump();
    const double v = section[key].get<double>();
    EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " = " << v;
  }
}

TEST(BenchCli, SyntheticSequenceReportsDataDerivedRatesAndPositiveTimings) {
  testing::TempDir tmp;
  const auto seq = tmp.Path() / "seq";
  testing::WriteSynthetic(testing::MakeSyntheticSequence(48, 3),
                          seq);  // 1.6 s at 30 Hz, 16 kHz audio
  const auto out = tmp.Path() / "bench.json";
  const CliRun run = Doaslam("bench --seq " + seq.string() + " -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "DOA dprtf (63 bins, 7 mics), 1 thread: output rate"))
      << run.output;
  EXPECT_TRUE(Contains(run.output, "full pipeline (doaslam), 3 threads")) << run.output;
  const json r = ReadJson(out);

  EXPECT_EQ(r["sequence"]["images"], 48);
  EXPECT_NEAR(r["sequence"]["camera_rate_hz"].get<double>(), 30.0, 1e-6);
  EXPECT_TRUE(r["sequence"]["audio"].get<bool>());

  // 25600 samples in 256-sample frames every 128: (25600 - 256) / 128 + 1 = 199 frames in 1.6 s
  const json& doa = r["doa"];
  EXPECT_EQ(doa["method"], "dprtf");
  EXPECT_EQ(doa["threads"], 1);
  EXPECT_EQ(doa["mics"], 7);
  EXPECT_EQ(doa["bins"], 63);
  EXPECT_EQ(doa["frames"], 199);
  EXPECT_NEAR(doa["audio_s"].get<double>(), 1.6, 1e-9);
  EXPECT_NEAR(doa["output_rate_hz"].get<double>(), 125.0, 1.0);
  ExpectFinitePositive(doa, {"compute_s", "real_time_factor", "times_faster_than_real_time",
                             "cpu_s", "real_time_factor_cpu"});
  EXPECT_NEAR(doa["real_time_factor"].get<double>(),
              doa["compute_s"].get<double>() / doa["audio_s"].get<double>(), 1e-9);

  const json& vo = r["vo"];
  EXPECT_EQ(vo["method"], "vo");
  EXPECT_EQ(vo["threads"], 1);
  EXPECT_EQ(vo["frames"], 48);
  ExpectFinitePositive(
      vo, {"compute_s", "frames_per_s", "median_frame_ms", "wall_s", "frames_per_s_with_decoding",
           "cpu_s", "frames_per_s_with_decoding_cpu"});
  EXPECT_NEAR(vo["frames_per_s"].get<double>(), 48.0 / vo["compute_s"].get<double>(), 1e-6);

  // the pipeline's audio thread sees the same recording: the same DOA frames
  const json& p = r["pipeline"];
  EXPECT_EQ(p["method"], "doaslam");
  EXPECT_EQ(p["threads"], 3);  // audio, vision, image decoding
  EXPECT_EQ(p["frames"], 48);
  EXPECT_EQ(p["doa_frames"], 199);
  EXPECT_NEAR(p["doa_output_rate_hz"].get<double>(), 199.0 / 1.6, 1e-9);
  ExpectFinitePositive(p, {"wall_s", "frames_per_s", "times_real_time", "doa_real_time_factor",
                           "odometry_ms_per_frame", "mask_ms_per_frame", "vision_thread_cpu_s",
                           "process_cpu_s", "frames_per_s_vision_cpu"});
  EXPECT_GE(p["process_cpu_s"].get<double>(), p["vision_thread_cpu_s"].get<double>());
  EXPECT_NEAR(p["times_real_time"].get<double>(), p["frames_per_s"].get<double>() / 30.0, 1e-6);

  ExpectFinitePositive(r["memory"], {"peak_rss_mib"});
  const json& m = r["machine"];
  EXPECT_FALSE(m["cpu"].get<std::string>().empty());
  EXPECT_GE(m["cores"].get<int>(), 1);
  EXPECT_FALSE(m["compiler"].get<std::string>().empty());
  EXPECT_FALSE(m["build_type"].get<std::string>().empty());
  EXPECT_EQ(m["doaslam_version"], kVersion);
  EXPECT_TRUE(r["notes"].empty());
}

TEST(BenchCli, JsonFlagPrintsTheReportInsteadOfTheTable) {
  testing::TempDir tmp;
  const auto seq = tmp.Path() / "seq";
  testing::WriteSynthetic(testing::MakeSyntheticSequence(10, 4), seq);
  const CliRun run = Doaslam("bench --seq " + seq.string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(Contains(run.output, "peak resident memory")) << run.output;
  const json r = json::parse(run.output);
  EXPECT_EQ(r["vo"]["frames"], 10);
  EXPECT_EQ(r["pipeline"]["frames"], 10);
}

TEST(BenchCli, SequenceWithoutAudioMeasuresVoAndSaysWhatWasSkipped) {
  testing::TempDir tmp;
  const auto out = tmp.Path() / "bench.json";
  const CliRun run = Doaslam("bench --seq " + kTumSlice.string() + " -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "has no audio (audio.wav); measuring VO only")) << run.output;
  const json r = ReadJson(out);
  EXPECT_TRUE(r["doa"].is_null());
  EXPECT_TRUE(r["pipeline"].is_null());
  EXPECT_EQ(r["vo"]["frames"], 114);
  ExpectFinitePositive(r["vo"], {"frames_per_s", "median_frame_ms"});
  ASSERT_EQ(r["notes"].size(), 1u);
  EXPECT_TRUE(
      Contains(r["notes"][0].get<std::string>(), "DOA and the full pipeline were not measured"));
}

TEST(BenchCli, NeitherOrBothSourcesIsBadUsage) {
  const std::vector<std::string> cases = {"bench",
                                          "bench --seq " + kTumSlice.string() + " --scenario mo1"};
  for (const std::string& args : cases) {
    const CliRun run = Doaslam(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_TRUE(Contains(run.output, "give either --seq SEQ or --scenario NAME")) << run.output;
  }
}

TEST(BenchCli, MissingSequenceFolderExitsWith2AndNamesIt) {
  const CliRun run = Doaslam("bench --seq /nonexistent/doaslam-bench-seq");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "'/nonexistent/doaslam-bench-seq' is not a sequence folder (it does not exist)"))
      << run.output;
}

TEST(BenchCli, UnknownScenarioListsTheBuiltIns) {
  const CliRun run = Doaslam("bench --scenario mo9");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(run.output, "unknown built-in scenario 'mo9'")) << run.output;
  EXPECT_TRUE(Contains(run.output, "mo1")) << run.output;
}

TEST(BenchCli, DurationOnlyShortensAScenario) {
  const CliRun with_seq = Doaslam("bench --seq " + kTumSlice.string() + " --duration 2");
  EXPECT_EQ(with_seq.exit_code, 2);
  EXPECT_TRUE(Contains(with_seq.output, "--duration shortens a simulated --scenario"))
      << with_seq.output;
  const CliRun zero = Doaslam("bench --scenario mo1 --duration 0");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_TRUE(Contains(zero.output, "--duration 0")) << zero.output;
  EXPECT_TRUE(Contains(zero.output, "duration_s = 0 must lie in (0, 3600] s")) << zero.output;
}

}  // namespace
}  // namespace doaslam
