// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam eval ate|rpe GT EST`: trajectory error with the TUM benchmark's definitions.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/eval/trajectory_error.hpp"

namespace doaslam::apps {

namespace {

struct EvalArgs {
  std::string groundtruth, estimate;
  std::string align = "se3";
  double max_diff_s = 0.02;
  double offset_s = 0.0;
  double scale = 1.0;
  double delta = 1.0;
  std::string delta_unit = "s";
  bool json = false;
};

nlohmann::json ToJson(const eval::ErrorStatistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"sse", s.sse},       {"pairs", s.count}};
}

void PrintLines(const std::string& prefix, const eval::ErrorStatistics& s, const char* unit) {
  const std::pair<const char*, double> rows[] = {{"rmse", s.rmse},     {"mean", s.mean},
                                                 {"median", s.median}, {"std", s.std},
                                                 {"min", s.min},       {"max", s.max}};
  for (const auto& [name, value] : rows) {
    std::printf("%s.%s %.6f %s\n", prefix.c_str(), name, value, unit);
  }
}

void AddCommonOptions(CLI::App* cmd, EvalArgs& args) {
  cmd->add_option("GT", args.groundtruth, "Ground-truth TUM trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("EST", args.estimate, "Estimated TUM trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--offset", args.offset_s, "seconds added to the estimate's timestamps");
  cmd->add_option("--scale", args.scale, "factor applied to the estimate's positions")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", args.json, "print one JSON object instead of lines");
}

void RunAte(const EvalArgs& args) {
  const Trajectory gt = dataset::ReadTumTrajectory(args.groundtruth);
  const Trajectory est = dataset::ReadTumTrajectory(args.estimate);
  eval::AteOptions options;
  options.association = {.max_difference_s = args.max_diff_s, .offset_s = args.offset_s};
  options.alignment = eval::ParseAlignment(args.align);
  options.scale = args.scale;
  const eval::AteResult r = eval::ComputeAte(gt, est, options);
  const auto& a = r.alignment;
  if (args.json) {
    nlohmann::json j = ToJson(r.translation_m);
    j["unit"] = "m";
    j["align"] = args.align;
    j["max_diff_s"] = args.max_diff_s;
    j["offset_s"] = args.offset_s;
    j["alignment_scale"] = a.scale;
    j["reliable"] = a.reliable;
    if (!a.reliable) j["warning"] = a.warning;
    std::cout << j.dump(2) << "\n";
    return;
  }
  if (!a.reliable) std::cerr << "warning: alignment unreliable: " << a.warning << "\n";
  PrintLines("ate", r.translation_m, "m");
  std::printf("ate.pairs %zu\n", r.translation_m.count);
  if (options.alignment == eval::Alignment::kSim3) std::printf("ate.scale %.6f\n", a.scale);
}

void RunRpe(const EvalArgs& args) {
  const Trajectory gt = dataset::ReadTumTrajectory(args.groundtruth);
  const Trajectory est = dataset::ReadTumTrajectory(args.estimate);
  const eval::RpeOptions options{.delta = args.delta,
                                 .delta_unit = eval::ParseDeltaUnit(args.delta_unit),
                                 .offset_s = args.offset_s,
                                 .scale = args.scale};
  const eval::RpeResult r = eval::ComputeRpe(gt, est, options);
  if (args.json) {
    nlohmann::json j{{"trans", ToJson(r.translation_m)}, {"rot", ToJson(r.rotation_deg)},
                     {"delta", args.delta}, {"delta_unit", args.delta_unit},
                     {"offset_s", args.offset_s}, {"trans_unit", "m"}, {"rot_unit", "deg"}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  PrintLines("rpe.trans", r.translation_m, "m");
  PrintLines("rpe.rot", r.rotation_deg, "deg");
  std::printf("rpe.pairs %zu\n", r.translation_m.count);
}

}  // namespace

void RegisterEvalCommand(CLI::App& app) {
  auto* eval_cmd = app.add_subcommand("eval", "Evaluate estimates against ground truth");
  eval_cmd->require_subcommand(1);

  auto ate_args = std::make_shared<EvalArgs>();
  auto* ate = eval_cmd->add_subcommand("ate", "Absolute trajectory error (TUM evaluate_ate)");
  AddCommonOptions(ate, *ate_args);
  ate->add_option("--align", ate_args->align, "se3 (TUM default), sim3 (monocular) or none")
      ->check(CLI::IsMember({"se3", "sim3", "none"}));
  ate->add_option("--max-diff", ate_args->max_diff_s, "association window in seconds")
      ->check(CLI::PositiveNumber);
  ate->callback([ate_args] { RunAte(*ate_args); });

  auto rpe_args = std::make_shared<EvalArgs>();
  auto* rpe = eval_cmd->add_subcommand("rpe", "Relative pose error (TUM evaluate_rpe --fixed_delta)");
  AddCommonOptions(rpe, *rpe_args);
  rpe->add_option("--delta", rpe_args->delta, "pair spacing")->check(CLI::PositiveNumber);
  rpe->add_option("--delta-unit", rpe_args->delta_unit, "s (seconds) or f (frames)")
      ->check(CLI::IsMember({"s", "f"}));
  rpe->callback([rpe_args] { RunRpe(*rpe_args); });
}

}  // namespace doaslam::apps
