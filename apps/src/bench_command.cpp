// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam bench --seq SEQ | --scenario NAME [--duration S] [--json] [-o FILE]`: end-to-end speed
// of what the seed paper's Table 2 reports: DOA output rate and real-time factor of the dprtf
// localiser on one thread, VO frames/s on one thread, the doaslam pipeline's frames/s on its two
// threads, and the peak resident memory, with the machine and build they were measured on.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/dataset/scenario.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/sequence_generator.hpp"
#include "machine_facts.hpp"
#include "method_runner.hpp"
#include "progress_bar.hpp"

namespace doaslam::apps {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct BenchArgs {
  std::string seq;
  std::string scenario;
  std::optional<double> duration_s;
  bool json = false;
  std::string output;  // JSON file to write (empty: none)
};

// a fresh folder under the system temp dir for a simulated sequence, removed at scope exit
class ScratchFolder {
 public:
  ScratchFolder() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("doaslam-bench-" + std::to_string(rd()) + std::to_string(rd()));
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& Path() const { return path_; }

 private:
  std::filesystem::path path_;
};

double Ratio(double num, double den) { return den > 0.0 ? num / den : 0.0; }

// CPU time of the calling thread or of the whole process, s: unlike wall time, not inflated by
// other jobs on the machine
double Cpu_s(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double ThreadCpu_s() { return Cpu_s(CLOCK_THREAD_CPUTIME_ID); }
double ProcessCpu_s() { return Cpu_s(CLOCK_PROCESS_CPUTIME_ID); }

// the built-in scenario `name`, with the --duration override, written to `dir` as simulate does
void SimulateScenario(const BenchArgs& args, const std::filesystem::path& dir) {
  dataset::Scenario s = dataset::BuiltinScenario(args.scenario);
  std::string note;
  if (args.duration_s) {
    s.duration_s = *args.duration_s;
    note = "doaslam bench overrides: duration_s=" + Fmt("%g", *args.duration_s);
    try {
      dataset::ValidateScenario(s);
    } catch (const InputError& e) {
      throw InputError("--duration " + Fmt("%g", *args.duration_s) + ": " + e.what());
    }
  }
  GenerateWithProgress(
      s, dir,
      {.num_threads = DefaultThreads(), .scenario_label = args.scenario, .scenario_note = note});
}

// why the DOA parts cannot run on `seq` (empty: they can)
std::string WhyNoDoa(const dataset::Sequence& seq) {
  if (!seq.HasAudio()) return "the sequence has no audio (audio.wav)";
  if (!seq.GetCalibration().array)
    return "the calibration has no array block (microphone geometry)";
  return "";
}

// the dprtf localiser alone over the whole recording on this thread, in the pipeline's settings
// and chunks: frames out, audio in, and the time inside the localiser
json MeasureDoa(const dataset::Sequence& seq, const PipelineOptions& pipeline) {
  DoaOptions options = pipeline.doa;
  options.method = DoaMethod::kDprtf;
  const ArrayGeometry& array = *seq.GetCalibration().array;
  const AudioSignal audio = seq.LoadAudio(options.stft.sample_rate_hz);
  auto localizer = MakeDoaLocalizer(array, options);
  const Eigen::Index n = audio.NumFrames(), chunk = pipeline.audio_chunk_samples;
  ProgressBar bar("bench dprtf", static_cast<std::size_t>((n + chunk - 1) / chunk));
  long long frames = 0;
  Clock::duration compute{};
  const double cpu0_s = ThreadCpu_s();
  for (Eigen::Index first = 0; first < n; first += chunk) {
    const auto t0 = Clock::now();
    localizer->Push(audio.samples.middleCols(first, std::min(chunk, n - first)),
                    [&frames](const DoaFrame&) { ++frames; });
    compute += Clock::now() - t0;
    bar.Update(static_cast<std::size_t>(first / chunk + 1));
  }
  const double cpu_s = ThreadCpu_s() - cpu0_s;
  const double compute_s = std::chrono::duration<double>(compute).count();
  const double audio_s = audio.Duration_s();
  return {{"method", ToString(options.method)},
          {"threads", 1},
          {"bins", options.stft.last_bin - options.stft.first_bin + 1},
          {"mics", array.NumMics()},
          {"frames", frames},
          {"audio_s", audio_s},
          {"compute_s", compute_s},
          {"output_rate_hz", Ratio(static_cast<double>(frames), audio_s)},
          {"real_time_factor", Ratio(compute_s, audio_s)},
          {"times_faster_than_real_time", Ratio(audio_s, compute_s)},
          {"cpu_s", cpu_s},
          {"real_time_factor_cpu", Ratio(cpu_s, audio_s)}};
}

struct MethodRun {
  RunOutput out;
  double thread_cpu_s = 0.0;   // CPU time of this (the vision) thread
  double process_cpu_s = 0.0;  // CPU time of all threads (audio, vision, image decoding)
};

MethodRun RunMethod(const dataset::Sequence& seq, const std::string& method) {
  RunRequest request{.method = ParseMethod(method)};
  request.pipeline.doa_warmup_s = 0.0;  // every image through the odometry: the steady-state rate
  std::unique_ptr<ProgressBar> bar;
  const double thread0_s = ThreadCpu_s(), process0_s = ProcessCpu_s();
  MethodRun run{.out = RunOnSequence(seq, request, [&](std::size_t done, std::size_t total) {
                  if (!bar) bar = std::make_unique<ProgressBar>("bench " + method, total);
                  bar->Update(done);
                })};
  run.thread_cpu_s = ThreadCpu_s() - thread0_s;
  run.process_cpu_s = ProcessCpu_s() - process0_s;
  return run;
}

// method `vo`: odometry time only (one thread), and the whole run with the images decoded one
// ahead on a second thread; its CPU time is that of both
json MeasureVo(const dataset::Sequence& seq) {
  const MethodRun run = RunMethod(seq, "vo");
  const RunOutput& out = run.out;
  std::vector<double> ms;
  for (const auto& f : out.frames) ms.push_back(f.stats.total_ms);
  std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
  const auto& t = out.timings;
  const auto frames = static_cast<double>(t.images);
  return {{"method", "vo"},
          {"threads", 1},
          {"frames", t.images},
          {"compute_s", t.vo_compute_s},
          {"frames_per_s", Ratio(frames, t.vo_compute_s)},
          {"median_frame_ms", ms[ms.size() / 2]},
          {"wall_s", t.wall_s},
          {"frames_per_s_with_decoding", Ratio(frames, t.wall_s)},
          {"cpu_s", run.process_cpu_s},
          {"frames_per_s_with_decoding_cpu", Ratio(frames, run.process_cpu_s)}};
}

// the doaslam pipeline: audio thread (DOA), vision thread (masks, odometry) and image decoding
json MeasurePipeline(const dataset::Sequence& seq, double camera_rate_hz) {
  const MethodRun run = RunMethod(seq, "doaslam");
  const auto& t = run.out.timings;
  const auto frames = static_cast<double>(t.images);
  const double fps = Ratio(frames, t.wall_s);
  return {{"method", "doaslam"},
          {"threads", 3},
          {"frames", t.images},
          {"wall_s", t.wall_s},
          {"frames_per_s", fps},
          {"times_real_time", Ratio(fps, camera_rate_hz)},
          {"doa_frames", t.doa_frames},
          {"doa_output_rate_hz", Ratio(static_cast<double>(t.doa_frames), t.audio_duration_s)},
          {"doa_real_time_factor", Ratio(t.doa_compute_s, t.audio_duration_s)},
          {"odometry_ms_per_frame", 1000.0 * Ratio(t.vo_compute_s, frames)},
          {"mask_ms_per_frame", 1000.0 * Ratio(t.mask_compute_s, frames)},
          {"vision_thread_cpu_s", run.thread_cpu_s},
          {"process_cpu_s", run.process_cpu_s},
          {"frames_per_s_vision_cpu", Ratio(frames, run.thread_cpu_s)}};
}

json MachineJson(const MachineFacts& m, double load_after) {
  return {{"cpu", m.cpu_model},
          {"cores", m.cores},
          {"load_average_1min_before", m.load_average_1min},
          {"load_average_1min_after", load_after},
          {"compiler", m.compiler},
          {"build_type", m.build_type},
          {"cxx_flags", m.cxx_flags},
          {"doaslam_version", m.version}};
}

json SequenceJson(const dataset::Sequence& seq, const std::string& label, double camera_rate_hz) {
  const auto& frames = seq.Frames();
  const auto& camera = seq.GetCalibration().camera;
  return {{"name", label},
          {"images", frames.size()},
          {"width", camera.width},
          {"height", camera.height},
          {"camera_rate_hz", camera_rate_hz},
          {"duration_s", frames.back().rgb_t_s - frames.front().rgb_t_s},
          {"audio", seq.HasAudio()}};
}


void PrintTable(const json& r) {
  const json& s = r["sequence"];
  const json& m = r["machine"];
  std::printf("doaslam bench: %s, %d images %dx%d at %.1f Hz\n",
              s["name"].get<std::string>().c_str(), s["images"].get<int>(), s["width"].get<int>(),
              s["height"].get<int>(), s["camera_rate_hz"].get<double>());
  std::printf("machine: %s, %d cores, load %.2f -> %.2f; %s %s (%s); doaslam %s\n\n",
              m["cpu"].get<std::string>().c_str(), m["cores"].get<int>(),
              m["load_average_1min_before"].get<double>(),
              m["load_average_1min_after"].get<double>(), m["compiler"].get<std::string>().c_str(),
              m["build_type"].get<std::string>().c_str(), m["cxx_flags"].get<std::string>().c_str(),
              m["doaslam_version"].get<std::string>().c_str());
  std::vector<std::pair<std::string, std::string>> rows;
  if (const json& d = r["doa"]; !d.is_null()) {
    const std::string what = "DOA " + d["method"].get<std::string>() + " (" +
                             std::to_string(d["bins"].get<int>()) + " bins, " +
                             std::to_string(d["mics"].get<int>()) + " mics), 1 thread";
    rows.emplace_back(what + ": output rate", Fmt("%.1f frames/s of audio", d["output_rate_hz"]));
    rows.emplace_back(
        what + ": real-time factor",
        Fmt("%.3f", d["real_time_factor"]) +
            Fmt(" (%.1fx faster than real time); ", d["times_faster_than_real_time"]) +
            Fmt("%.3f in CPU time", d["real_time_factor_cpu"]));
  }
  const json& v = r["vo"];
  rows.emplace_back("VO (vo), 1 thread, odometry only",
                    Fmt("%.1f frames/s", v["frames_per_s"]) +
                        Fmt(" (median %.2f ms/frame)", v["median_frame_ms"]));
  rows.emplace_back("VO (vo), with image decoding on a 2nd thread",
                    Fmt("%.1f frames/s", v["frames_per_s_with_decoding"]) +
                        Fmt("; %.1f in CPU time", v["frames_per_s_with_decoding_cpu"]));
  if (const json& p = r["pipeline"]; !p.is_null()) {
    rows.emplace_back("doaslam vision thread per image",
                      Fmt("%.2f ms odometry + ", p["odometry_ms_per_frame"]) +
                          Fmt("%.2f ms masking", p["mask_ms_per_frame"]));
    rows.emplace_back("full pipeline (doaslam), 3 threads",
                      Fmt("%.1f frames/s", p["frames_per_s"]) +
                          Fmt(" (%.2fx real time), ", p["times_real_time"]) +
                          Fmt("DOA at %.1f Hz, ", p["doa_output_rate_hz"]) +
                          Fmt("RTF %.3f", p["doa_real_time_factor"]));
    rows.emplace_back(
        "full pipeline, vision thread CPU time",
        Fmt("%.2f s", p["vision_thread_cpu_s"]) +
            Fmt(" (%.1f frames/s with a core to itself); ", p["frames_per_s_vision_cpu"]) +
            Fmt("all threads %.2f s", p["process_cpu_s"]));
  }
  rows.emplace_back("peak resident memory", Fmt("%.0f MiB", r["memory"]["peak_rss_mib"]));
  std::size_t width = 0;
  for (const auto& row : rows) width = std::max(width, row.first.size());
  for (const auto& [label, value] : rows) {
    std::printf("  %-*s  %s\n", static_cast<int>(width), label.c_str(), value.c_str());
  }
  for (const auto& note : r["notes"]) std::printf("note: %s\n", note.get<std::string>().c_str());
}

void RunBench(const BenchArgs& args) {
  if (args.seq.empty() == args.scenario.empty()) {
    throw InputError("bench: give either --seq SEQ or --scenario NAME (one of them)");
  }
  if (args.duration_s && args.scenario.empty()) {
    throw InputError(
        "bench: --duration shortens a simulated --scenario; it does not apply to --seq");
  }
  RequireOutputFiles({{"-o", args.output}});
  std::optional<ScratchFolder> scratch;
  std::filesystem::path dir = args.seq;
  std::string label = args.seq;
  if (!args.scenario.empty()) {
    scratch.emplace();
    dir = scratch->Path();
    label = args.scenario + " (simulated)";
    SimulateScenario(args, dir);
  }
  const dataset::Sequence seq = dataset::Sequence::Open(dir);
  for (const auto& w : seq.Warnings()) std::cerr << w << "\n";
  const auto& frames = seq.Frames();
  if (frames.size() < 2) {
    throw InputError("bench: '" + dir.string() + "' has " + std::to_string(frames.size()) +
                     " rgb/depth pair(s); frame rates need at least 2");
  }
  const double camera_rate_hz =
      Ratio(static_cast<double>(frames.size() - 1), frames.back().rgb_t_s - frames.front().rgb_t_s);

  const MachineFacts machine = CollectMachineFacts();
  const bool windowed = ResetPeakResidentMemory();
  json report = {{"sequence", SequenceJson(seq, label, camera_rate_hz)},
                 {"doa", nullptr},
                 {"pipeline", nullptr},
                 {"notes", json::array()}};
  const std::string no_doa = WhyNoDoa(seq);
  if (!no_doa.empty()) std::cerr << "doaslam bench: " << no_doa << "; measuring VO only\n";
  if (no_doa.empty()) {
    report["doa"] = MeasureDoa(seq, PipelineOptions{});
  } else {
    report["notes"].push_back(no_doa + ": DOA and the full pipeline were not measured");
  }
  report["vo"] = MeasureVo(seq);
  if (no_doa.empty()) report["pipeline"] = MeasurePipeline(seq, camera_rate_hz);
  report["memory"] = {{"peak_rss_mib", PeakResidentMemory_mib()},
                      {"scope", windowed ? "measurement" : "process"}};
  report["machine"] = MachineJson(machine, CollectMachineFacts().load_average_1min);
  if (!args.output.empty()) dataset::WriteTextFile(args.output, report.dump(2) + "\n");
  if (args.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    PrintTable(report);
  }
}

}  // namespace

void RegisterBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench", "Measure DOA rate, VO and full-pipeline frames/s and peak memory on a sequence");
  cmd->add_option("--seq", args->seq, "Sequence folder (doaslam format or plain TUM RGB-D)");
  cmd->add_option("--scenario", args->scenario,
                  "Built-in scenario to simulate into a temporary folder first (e.g. mo1)");
  cmd->add_option("--duration", args->duration_s,
                  "Seconds to simulate (with --scenario; default: the scenario's own)");
  cmd->add_flag("--json", args->json, "Print the measurements as JSON instead of a table");
  cmd->add_option("-o,--output", args->output, "Also write the measurements as JSON to this file");
  cmd->callback([args] { RunBench(*args); });
}

}  // namespace doaslam::apps
