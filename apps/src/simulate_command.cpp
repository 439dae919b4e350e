// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam simulate SCENARIO.yaml|BUILTIN -o SEQ`: render a scenario into a complete sequence.
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/dataset/scenario.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/sequence_generator.hpp"
#include "progress_bar.hpp"

namespace doaslam::apps {

namespace {

struct SimulateArgs {
  std::string scenario;
  std::string output;
  std::optional<long long> seed;
  std::optional<double> duration_s;
  std::optional<int> width, height;
  bool no_audio = false;
  int threads = 0;
  bool force = false;
  bool list = false;
  bool check = false;
};

// `--check`: what GenerateSequence checks first, and what it would write
void CheckOnly(const dataset::Scenario& s, bool audio) {
  int warnings = 0;
  static_cast<void>(sim::CheckScenario(s, audio, [&](const std::string& text) {
    std::cerr << "warning: " << text << "\n";
    ++warnings;
  }));
  std::cout << s.source_name << ": scenario '" << s.name << "' is valid: " << sim::NumFrames(s)
            << " frames of " << s.camera.width << "x" << s.camera.height << " at "
            << s.camera.rate_hz << " Hz, " << s.robots.size()
            << (s.robots.size() == 1 ? " robot, " : " robots, ")
            << (audio ? "audio at " + std::to_string(static_cast<long>(s.audio.sample_rate_hz)) +
                            " Hz"
                      : std::string("no audio"))
            << "; " << warnings << " warning" << (warnings == 1 ? "" : "s") << "\n";
}

void RunSimulate(const SimulateArgs& args) {
  if (args.list) {
    for (const auto& name : dataset::BuiltinScenarioNames()) {
      const auto s = dataset::BuiltinScenario(name);
      std::cout << name << "\t" << s.robots.size() << " robots, " << s.duration_s << " s, room "
                << s.room.size_m.x() << " x " << s.room.size_m.y() << " x " << s.room.size_m.z()
                << " m\n";
    }
    return;
  }
  if (args.scenario.empty()) throw InputError("simulate: give a scenario file or built-in name");
  if (args.output.empty() && !args.check) {
    throw InputError("simulate: give the output folder with -o SEQ (or --check)");
  }
  if (args.check && !args.output.empty()) {
    throw InputError("simulate: --check writes nothing; drop -o " + args.output);
  }
  if (args.width.has_value() != args.height.has_value()) {
    throw InputError("simulate: give --width and --height together");
  }
  // a regular file wins; otherwise a built-in name, or a path that is reported as missing
  const auto& names = dataset::BuiltinScenarioNames();
  const bool is_builtin = std::find(names.begin(), names.end(), args.scenario) != names.end();
  const bool is_file = std::filesystem::is_regular_file(args.scenario) ||
                       (!is_builtin && args.scenario.find_first_of("/.") != std::string::npos);
  dataset::Scenario s =
      is_file ? dataset::ReadScenario(args.scenario) : dataset::BuiltinScenario(args.scenario);
  // command-line overrides, recorded in a comment of the scenario copy
  std::string note;
  if (args.seed) {
    if (*args.seed < 0) throw InputError("--seed " + std::to_string(*args.seed) + ": must be >= 0");
    s.seed = static_cast<std::uint64_t>(*args.seed);
    note += " seed=" + std::to_string(*args.seed);
  }
  if (args.duration_s) {
    s.duration_s = *args.duration_s;
    note += " duration_s=" + std::to_string(*args.duration_s);
  }
  if (args.width) {
    s.camera.width = *args.width;
    s.camera.height = *args.height;
    note += " width=" + std::to_string(*args.width) + " height=" + std::to_string(*args.height);
  }
  if (!note.empty()) {
    try {
      dataset::ValidateScenario(s);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (after the command-line overrides" + note + ")");
    }
  }
  if (args.check) {
    CheckOnly(s, !args.no_audio);
    return;
  }
  sim::GenerateOptions options{
      .audio = !args.no_audio,
      .num_threads = args.threads > 0 ? args.threads : DefaultThreads(),
      .overwrite = args.force,
      .scenario_label = args.scenario,
      .scenario_note = note.empty() ? "" : "doaslam simulate overrides:" + note};
  GenerateWithProgress(s, args.output, options);
  std::cout << "wrote " << args.output << " (" << sim::NumFrames(s) << " frames"
            << (args.no_audio ? "" : ", audio") << ")\n";
}

}  // namespace

void RegisterSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand(
      "simulate", "Render a scenario (file or built-in) into a complete doaslam sequence");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file or built-in name (see --list)");
  cmd->add_option("-o,--output", args->output, "Output sequence folder");
  // checked as text: CLI11 would clamp a number past the range of a long long
  cmd->add_option("--seed", args->seed, "Random seed (overrides the scenario's)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            long long value = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (ec != std::errc() || end != text.data() + text.size() || value < 0) {
              return "expected a whole number from 0 to " +
                     std::to_string(std::numeric_limits<long long>::max()) + ", got " + text;
            }
            return {};
          },
          "SEED"));
  cmd->add_option("--duration", args->duration_s, "Duration in seconds (overrides the scenario's)");
  cmd->add_option("--width", args->width, "Image width in pixels")->check(CLI::Range(16, 4096));
  cmd->add_option("--height", args->height, "Image height in pixels")->check(CLI::Range(16, 4096));
  cmd->add_flag("--no-audio", args->no_audio, "Skip audio.wav, audio.txt and doa_groundtruth.txt");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(NonNegative());
  cmd->add_flag("--force", args->force, "Replace an existing output folder");
  cmd->add_flag("--list", args->list, "List the built-in scenarios");
  cmd->add_flag("--check", args->check,
                "Check the scenario (file, motions, bodies, array) and write nothing");
  cmd->callback([args] { RunSimulate(*args); });
}

}  // namespace doaslam::apps
