// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam leaderboard SEQ...|SUITE_DIR --methods ... -o REPORT_DIR`: every method on every
// sequence, scored, tabulated and reported. Runs are cached by sequence content, method and
// executable, so an interrupted or repeated leaderboard reuses finished runs.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_weights.hpp"
#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/error.hpp"
#include "doaslam/eval/leaderboard.hpp"
#include "doaslam/eval/report.hpp"
#include "doaslam/version.hpp"
#include "machine_facts.hpp"
#include "method_runner.hpp"
#include "progress_bar.hpp"

namespace doaslam::apps {

namespace {

namespace fs = std::filesystem;

struct LeaderboardArgs {
  std::vector<std::string> inputs;
  std::optional<std::string> methods;  // not given: DefaultMethods()
  std::string output;
  int jobs = 1;
};

// FNV-1a, 64 bit
std::uint64_t Fnv(std::uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Bytes of the running executable, hashed once: a rebuilt doaslam (changed defaults or code)
// never reuses the runs of another build of the same version.
std::uint64_t ExecutableHash() {
  static const std::uint64_t hash = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;
    std::vector<char> buffer(1 << 20);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      h = Fnv(h, std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())));
    }
    return h;
  }();
  return hash;
}

// Signature of a run: the executable, the method, and the sequence's content (every file's path
// and size, and the bytes of its text files).
std::string SequenceKey(const fs::path& dir, const std::string& method) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir));
  }
  std::sort(files.begin(), files.end());
  std::uint64_t h = Fnv(ExecutableHash(), std::string(kVersion) + "|" + method);
  for (const auto& f : files) {
    const auto size = fs::file_size(dir / f);
    h = Fnv(h, f.string() + "|" + std::to_string(size));
    const auto ext = f.extension().string();
    if ((ext == ".txt" || ext == ".yaml") && size < (8u << 20)) h = Fnv(h, dataset::ReadTextFile(dir / f));
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::vector<fs::path> ExpandInputs(const std::vector<std::string>& inputs) {
  std::vector<fs::path> sequences;
  for (const auto& in : inputs) {
    const fs::path p(in);
    if (!fs::is_directory(p)) throw InputError("'" + in + "' is not a folder");
    if (fs::exists(p / "rgb.txt")) {
      sequences.push_back(p);
      continue;
    }
    std::vector<fs::path> children;
    for (const auto& e : fs::directory_iterator(p)) {
      if (e.is_directory() && fs::exists(e.path() / "rgb.txt")) children.push_back(e.path());
    }
    if (children.empty()) throw InputError("'" + in + "' is neither a sequence nor a folder of sequences");
    std::sort(children.begin(), children.end());
    sequences.insert(sequences.end(), children.begin(), children.end());
  }
  return sequences;
}

struct Task {
  fs::path sequence;
  std::string name;
  MethodSpec method;
  fs::path run_dir;
};

// The cached products of one run (what the scores and the report need).
struct CachedRun {
  Trajectory trajectory;
  std::vector<dataset::DoaEstimate> doa;
  nlohmann::json info;  // timings, frames, lost, zones counts, failure
  std::optional<dataset::DoaWeightTable> weights;
  cv::Mat sample_frame;
};

// Runs the task and writes its products into its run folder; returns the run's info.json content.
nlohmann::json RunIntoCache(const Task& task,
                            const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto seq = dataset::Sequence::Open(task.sequence);
  RunRequest request{.method = task.method, .keep_weights = task.method.UsesDoa()};
  const RunOutput out = RunOnSequence(seq, request, progress);
  dataset::WriteTumTrajectory(task.run_dir / "traj.txt", out.trajectory);
  if (task.method.UsesDoa()) dataset::WriteDoaEstimates(task.run_dir / "doa.txt", out.doa);
  if (out.weights && !out.weights->t_s.empty()) {
    dataset::WriteDoaWeightTable(task.run_dir / "weights.csv", *out.weights);
  }
  if (!out.sample_frame.empty()) dataset::WritePng(task.run_dir / "sample.png", out.sample_frame);
  const StateCounts counts = CountStates(out.frames);
  const auto& t = out.timings;
  nlohmann::json info = {{"frames", out.frames.size()}, {"lost", counts.lost},
                         {"uninitialised", counts.not_initialised},
                         {"odometry_frames", counts.odometry_frames}, {"vo_s", t.vo_compute_s},
                         {"doa_s", t.doa_compute_s}, {"wall_s", t.wall_s},
                         {"audio_s", t.audio_duration_s}};
  if (out.inliers_counted > 0) {
    info["inliers_on_moving"] = {out.inliers_on_moving, out.inliers_counted};
  }
  if (out.zones) {
    info["zones"] = {out.zones->predicted_px, out.zones->truth_px, out.zones->intersection_px,
                     out.zones->union_px};
  }
  return info;
}

// Runs the task unless its cache is complete; returns the cached products.
CachedRun RunOrLoad(const Task& task, const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::string key = SequenceKey(task.sequence, task.method.Name());
  const fs::path key_file = task.run_dir / "key.txt";
  const bool cached = fs::exists(key_file) && dataset::ReadTextFile(key_file) == key;
  if (!cached) {
    fs::remove_all(task.run_dir);
    fs::create_directories(task.run_dir);
    nlohmann::json info;
    try {
      info = RunIntoCache(task, progress);
    } catch (const InputError& e) {
      // a sequence the method cannot run on is a result; an I/O failure is not, and is not cached
      info = {{"failure", e.what()}};
    } catch (...) {
      fs::remove_all(task.run_dir);
      throw;
    }
    dataset::WriteTextFile(task.run_dir / "info.json", info.dump(2));
    dataset::WriteTextFile(key_file, key);  // last: marks the run complete
  }
  CachedRun run;
  run.info = nlohmann::json::parse(dataset::ReadTextFile(task.run_dir / "info.json"));
  if (fs::exists(task.run_dir / "traj.txt")) run.trajectory = dataset::ReadTumTrajectory(task.run_dir / "traj.txt");
  if (fs::exists(task.run_dir / "doa.txt")) run.doa = dataset::ReadDoaEstimates(task.run_dir / "doa.txt");
  if (fs::exists(task.run_dir / "weights.csv")) run.weights = dataset::ReadDoaWeightTable(task.run_dir / "weights.csv");
  if (fs::exists(task.run_dir / "sample.png")) run.sample_frame = dataset::ReadRgb(task.run_dir / "sample.png");
  return run;
}

eval::MethodResult Score(const Task& task, const CachedRun& run, const dataset::Sequence& seq,
                         std::optional<eval::AteResult>* ate) {
  eval::MethodResult r{.sequence = task.name, .method = task.method.Name()};
  if (seq.Info() && seq.Info()->generator) r.scenario = seq.Info()->generator->scenario;
  if (run.info.contains("failure")) {
    r.failure = run.info["failure"];
    return r;
  }
  r.frames = run.info["frames"];
  r.lost_frames = run.info["lost"];
  r.uninitialised_frames = run.info["uninitialised"];
  const double vo_s = run.info["vo_s"], wall_s = run.info["wall_s"];
  const std::size_t odometry_frames = run.info["odometry_frames"];
  r.vo_fps = vo_s > 0 ? static_cast<double>(odometry_frames) / vo_s : 0.0;
  r.pipeline_fps = wall_s > 0 ? static_cast<double>(r.frames) / wall_s : 0.0;
  if (seq.GroundTruth() && run.trajectory.size() >= 3) {
    try {
      *ate = eval::ComputeAte(*seq.GroundTruth(), run.trajectory);
      r.ate_m = (*ate)->translation_m;
      const auto rpe = eval::ComputeRpe(*seq.GroundTruth(), run.trajectory);
      r.rpe_trans_m = rpe.translation_m;
      r.rpe_rot_deg = rpe.rotation_deg;
    } catch (const InputError&) {
      // too little overlap for a score: left empty, shown as n/a
    }
  }
  if (task.method.UsesDoa()) {
    const double audio_s = run.info["audio_s"];
    r.doa_realtime_factor = audio_s > 0 ? run.info["doa_s"].get<double>() / audio_s : 0.0;
    if (seq.DoaGroundTruth() && !seq.DoaGroundTruth()->empty()) {
      // Sequence::Open made sure the ground truth overlaps the audio, whose DOA frames these are
      r.doa = eval::ComputeDoaMetrics(*seq.DoaGroundTruth(), run.doa);
    }
  }
  if (run.info.contains("inliers_on_moving")) {
    const auto c = run.info["inliers_on_moving"];
    r.moving_inlier_share = c[0].get<double>() / c[1].get<double>();
  }
  if (run.info.contains("zones")) {
    const auto z = run.info["zones"];
    r.zones = eval::MaskScores{z[0], z[1], z[2], z[3]};
  }
  return r;
}

// The methods of --methods (DefaultMethods() when not given), each once: `vo+doa:dprtf` is
// `vo+doa` and would share its run folder.
std::vector<MethodSpec> ParseMethodList(const std::optional<std::string>& list) {
  if (!list) return DefaultMethods();
  std::vector<MethodSpec> methods;
  int position = 1;
  for (std::size_t start = 0; start <= list->size(); ++position) {
    const auto comma = std::min(list->find(',', start), list->size());
    const std::string name = list->substr(start, comma - start);
    if (name.empty()) {
      throw InputError("--methods '" + *list + "': entry " + std::to_string(position) +
                       " is empty; expected comma-separated method names");
    }
    MethodSpec method;
    try {
      method = ParseMethod(name);
    } catch (const InputError& e) {
      throw InputError(std::string("--methods: ") + e.what());
    }
    const bool seen = std::any_of(methods.begin(), methods.end(),
                                  [&](const MethodSpec& m) { return m.Name() == method.Name(); });
    if (seen) {
      throw InputError("--methods: '" + name + "' is listed twice (as " + method.Name() + ")");
    }
    methods.push_back(method);
    start = comma + 1;
  }
  return methods;
}

// Run folders are named after the sequence folders: two inputs of the same name would share them.
void RequireDistinctNames(const std::vector<fs::path>& sequences) {
  std::map<std::string, fs::path> by_name;
  for (const auto& seq : sequences) {
    const std::string name = fs::absolute(seq).lexically_normal().filename().string();
    const auto [it, inserted] = by_name.emplace(name, seq);
    if (!inserted) {
      throw InputError("sequences '" + it->second.string() + "' and '" + seq.string() + "' are both named '" +
                       name + "': the report needs distinct folder names");
    }
  }
}

void RunLeaderboard(const LeaderboardArgs& args) {
  const std::vector<MethodSpec> methods = ParseMethodList(args.methods);
  std::vector<std::string> method_names;
  for (const auto& m : methods) method_names.push_back(m.Name());
  const auto sequences = ExpandInputs(args.inputs);
  RequireDistinctNames(sequences);
  // every sequence is opened (its files read and checked) before the first run, so a broken file
  // fails at once instead of after the runs before it; a method a sequence cannot serve is a
  // result (`failed`), recorded by its run
  std::vector<dataset::Sequence> opened;
  for (const auto& seq_dir : sequences) opened.push_back(dataset::Sequence::Open(seq_dir));
  const fs::path out_dir(args.output);
  const bool new_folder = !fs::exists(out_dir);
  CreateOutputFolder(out_dir, "-o");
  fs::create_directories(out_dir / "runs");

  std::vector<Task> tasks;
  for (const auto& seq : sequences) {
    const std::string name = fs::absolute(seq).lexically_normal().filename().string();
    for (const auto& m : methods) {
      std::string safe = m.Name();
      std::replace(safe.begin(), safe.end(), ':', '_');
      tasks.push_back({seq, name, m, out_dir / "runs" / name / safe});
    }
  }

  // run (or load) every task, `jobs` at a time
  std::vector<CachedRun> runs(tasks.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      try {
        // one bar per run when runs go one at a time (parallel bars would overwrite each other)
        std::unique_ptr<ProgressBar> bar;
        const std::string label = tasks[i].name + " " + tasks[i].method.Name();
        runs[i] = RunOrLoad(tasks[i], [&](std::size_t done, std::size_t total) {
          if (args.jobs != 1) return;
          if (!bar) bar = std::make_unique<ProgressBar>(label, total);
          bar->Update(done);
        });
        if (args.jobs != 1) {
          std::lock_guard<std::mutex> lock(print_mutex);
          std::fprintf(stderr, "done: %s\n", label.c_str());
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(print_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, args.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) {
    // a report folder this call made holds no report: gone with the error (an existing one keeps
    // the runs cached before and during this call)
    if (new_folder) fs::remove_all(out_dir);
    std::rethrow_exception(error);
  }

  // score, tabulate, report
  std::vector<eval::MethodResult> results;
  std::vector<eval::ReportSequence> report;
  for (std::size_t s = 0; s < sequences.size(); ++s) {
    const fs::path& seq_dir = sequences[s];
    const dataset::Sequence& seq = opened[s];
    eval::ReportSequence section{.name = fs::absolute(seq_dir).lexically_normal().filename().string()};
    if (seq.GroundTruth()) section.groundtruth = *seq.GroundTruth();
    if (seq.DoaGroundTruth()) section.doa_groundtruth = *seq.DoaGroundTruth();
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (tasks[i].sequence != seq_dir) continue;
      std::optional<eval::AteResult> ate;
      results.push_back(Score(tasks[i], runs[i], seq, &ate));
      if (!runs[i].trajectory.empty()) section.estimates.push_back({tasks[i].method.Name(), runs[i].trajectory});
      if (ate) section.ate.push_back({tasks[i].method.Name(), *ate});
      const bool main_method = tasks[i].method == MethodSpec{.mask = MaskSource::kAdaptiveZones};
      if ((main_method || !section.doa) && runs[i].weights) {
        section.doa = runs[i].weights;
        section.doa_method = ToString(tasks[i].method.doa);
      }
      if ((main_method || section.sample_frame.empty()) && !runs[i].sample_frame.empty()) {
        section.sample_frame = runs[i].sample_frame;
        section.sample_caption = "middle frame with the sound zones of " + tasks[i].method.Name() + " (red)";
      }
    }
    report.push_back(std::move(section));
  }
  // the runs are cached per build (ExecutableHash), so the build that tabulates made them all
  const std::string md = "Runs made by " + BuildAndMachine(CollectMachineFacts()) + ".\n\n" +
                         eval::LeaderboardMarkdown(results, method_names);
  dataset::WriteTextFile(out_dir / "leaderboard.csv", eval::LeaderboardCsv(results));
  dataset::WriteTextFile(out_dir / "leaderboard.md", md);
  dataset::WriteTextFile(out_dir / "report.html", eval::ReportHtml("doaslam leaderboard", md, report));
  std::cout << md << "\nreport: " << (out_dir / "report.html").string() << "\n";
}

}  // namespace

void RegisterLeaderboardCommand(CLI::App& app) {
  auto args = std::make_shared<LeaderboardArgs>();
  auto* cmd = app.add_subcommand("leaderboard", "Run methods on sequences and write tables and an HTML report");
  cmd->add_option("SEQ", args->inputs, "Sequence folders, or folders of sequences")->required();
  std::string defaults;
  for (const auto& m : DefaultMethods()) defaults += (defaults.empty() ? "" : ",") + m.Name();
  cmd->add_option("--methods", args->methods, "Comma-separated methods (see doaslam run --help); default " + defaults);
  cmd->add_option("-o,--output", args->output, "Report folder (runs are cached inside it)")->required();
  cmd->add_option("--jobs", args->jobs, "Runs in parallel (each uses three threads: audio, vision and image decoding)")->check(CLI::Range(1, 64));
  cmd->callback([args] { RunLeaderboard(*args); });
}

}  // namespace doaslam::apps
