// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam eval ate|rpe|doa GT EST`: trajectory error with the TUM benchmark's definitions, DOA
// metrics as LOCATA defines them; `doaslam eval mask SEQ MASKS`: exclusion masks against the
// sequence's instance masks.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "mask_evaluation.hpp"
#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/eval/doa_metrics.hpp"
#include "doaslam/eval/trajectory_error.hpp"
#include "doaslam/error.hpp"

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
  double gate_deg = 30.0;
  std::string matches;  // eval doa --matches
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
  std::printf("%s.sse %.6f %s^2\n", prefix.c_str(), s.sse, unit);
}

// a TUM trajectory file that holds at least one pose (an empty one is bad input, named as such)
Trajectory ReadPoses(const std::string& path) {
  Trajectory poses = dataset::ReadTumTrajectory(path);
  if (poses.empty()) {
    throw InputError(path + ": no poses (expected 'timestamp tx ty tz qx qy qz qw' lines)");
  }
  return poses;
}

void AddCommonOptions(CLI::App* cmd, EvalArgs& args) {
  cmd->add_option("GT", args.groundtruth, "Ground-truth TUM trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("EST", args.estimate, "Estimated TUM trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--offset", args.offset_s, "seconds added to the estimate's timestamps")
      ->check(Finite());
  cmd->add_option("--scale", args.scale, "factor applied to the estimate's positions")
      ->check(InRange(eval::kMinScale, eval::kMaxScale));
  cmd->add_flag("--json", args.json, "print one JSON object instead of lines");
}

void RunAte(const EvalArgs& args) {
  const Trajectory gt = ReadPoses(args.groundtruth);
  const Trajectory est = ReadPoses(args.estimate);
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
  if (args.delta_unit == "f" && !(args.delta >= 1 && args.delta == std::floor(args.delta))) {
    throw InputError("--delta " + Fmt("%g", args.delta) +
                     ": a spacing in frames (--delta-unit f) is a whole number >= 1");
  }
  const Trajectory gt = ReadPoses(args.groundtruth);
  const Trajectory est = ReadPoses(args.estimate);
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

std::string Or(bool defined, double value, const char* format) {
  if (!defined) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string Or(const std::optional<double>& value, const char* format) {
  return Or(value.has_value(), value.value_or(0.0), format);
}

// `value` in JSON, or null when it is undefined
nlohmann::json OrNull(bool defined, double value) { return defined ? nlohmann::json(value) : nlohmann::json(nullptr); }
nlohmann::json OrNull(const std::optional<double>& value) {
  return OrNull(value.has_value(), value.value_or(0.0));
}

nlohmann::json ToJson(const eval::DoaMetrics& m) {
  nlohmann::json j{{"gate_deg", m.gate_deg}, {"frames", m.frames}, {"truths", m.truths},
                   {"estimates", m.estimates}, {"matched", m.matched},
                   {"miss_rate", m.miss_rate}, {"false_alarm_rate", m.false_alarm_rate},
                   {"false_alarms_per_s", m.false_alarms_per_s}, {"ospa1_deg", m.ospa1_deg},
                   {"ospa2_deg", m.ospa2_deg}, {"duration_s", m.duration_s}};
  j["mae_deg"] = OrNull(m.matched > 0, m.mae_deg);
  j["precision"] = OrNull(m.estimates > 0, m.precision);
  for (const auto& [id, pd] : m.detection_probability) j["detection_probability"][std::to_string(id)] = pd;
  return j;
}

// doa_groundtruth.txt's lines with the estimate assigned to each, "-" where it was missed
std::string MatchesText(const eval::DoaMetrics& m) {
  std::string text = "# timestamp source_id azimuth_deg elevation_deg range_m estimate_deg (gate " +
                     Or(true, m.gate_deg, "%g") + " deg; - = missed)\n";
  char line[160];
  for (const auto& [truth, estimate_deg] : m.truth_matches) {
    std::snprintf(line, sizeof(line), "%.6f %d %.6f %.6f %.6f ", truth.t_s, truth.source_id,
                  truth.azimuth_deg, truth.elevation_deg, truth.range_m);
    text += line;
    text += estimate_deg ? Or(true, *estimate_deg, "%.6f") + "\n" : "-\n";
  }
  return text;
}

void RunDoa(const EvalArgs& args) {
  RequireOutputFiles({{"--matches", args.matches}});
  std::filesystem::path gt_file = args.groundtruth;
  if (std::filesystem::is_directory(gt_file)) {
    // a sequence folder: none of its files or image folders is an output
    if (std::filesystem::exists(gt_file / "rgb.txt")) {
      RefuseOutputsInto(dataset::Sequence::Open(gt_file), {{"--matches", args.matches}});
    }
    gt_file /= "doa_groundtruth.txt";
  }
  std::error_code ec;
  for (const auto& input : {gt_file, std::filesystem::path(args.estimate)}) {
    if (!args.matches.empty() && std::filesystem::equivalent(args.matches, input, ec)) {
      throw InputError("--matches " + args.matches + ": would write over the input '" +
                       input.string() + "'; choose another path");
    }
  }
  const auto gt = dataset::ReadDoaGroundTruth(gt_file);
  if (gt.empty()) {
    throw InputError(gt_file.string() + ": no active source in any frame (expected 'timestamp "
                     "source_id azimuth_deg elevation_deg range_m' lines)");
  }
  const auto est = dataset::ReadDoaEstimates(args.estimate);
  std::vector<double> gates{args.gate_deg};
  if (args.gate_deg != 15.0) gates.push_back(15.0);  // LOCATA's 30 and Li et al.'s 15 (METRICS.md)
  nlohmann::json json_out;
  for (double gate : gates) {
    const eval::DoaMetrics m = eval::ComputeDoaMetrics(gt, est, {.gate_deg = gate});
    if (!args.matches.empty() && gate == gates.front()) {
      dataset::WriteTextFile(args.matches, MatchesText(m));
    }
    const std::string p = "doa.gate" + Or(true, gate, "%g") + ".";
    if (args.json) {
      json_out["gates"].push_back(ToJson(m));
      continue;
    }
    if (gate == gates.front()) {
      std::printf("doa.frames %zu\ndoa.truths %zu\ndoa.estimates %zu\ndoa.duration %.3f s\n",
                  m.frames, m.truths, m.estimates, m.duration_s);
      std::printf("doa.ospa1 %.3f deg\ndoa.ospa2 %.3f deg\n", m.ospa1_deg, m.ospa2_deg);
    }
    std::printf("%smae %s deg\n", p.c_str(), Or(m.matched > 0, m.mae_deg, "%.3f").c_str());
    std::printf("%smiss_rate %.4f\n%sfalse_alarm_rate %.4f\n%sfalse_alarms_per_s %.3f\n",
                p.c_str(), m.miss_rate, p.c_str(), m.false_alarm_rate, p.c_str(), m.false_alarms_per_s);
    std::printf("%sprecision %s\n", p.c_str(), Or(m.estimates > 0, m.precision, "%.4f").c_str());
    for (const auto& [id, pd] : m.detection_probability) {
      std::printf("%sdetection_probability.source%d %.4f\n", p.c_str(), id, pd);
    }
  }
  if (args.json) std::cout << json_out.dump(2) << "\n";
}

nlohmann::json ToJson(const eval::MaskScores& m) {
  return {{"precision", OrNull(m.Precision())},
          {"recall", OrNull(m.Recall())},
          {"iou", OrNull(m.Iou())},
          {"predicted_px", m.predicted_px}, {"truth_px", m.truth_px},
          {"intersection_px", m.intersection_px}, {"union_px", m.union_px}};
}

void PrintLines(const std::string& prefix, const eval::MaskScores& m) {
  std::printf("%s.precision %s\n", prefix.c_str(), Or(m.Precision(), "%.4f").c_str());
  std::printf("%s.recall %s\n", prefix.c_str(), Or(m.Recall(), "%.4f").c_str());
  std::printf("%s.iou %s\n", prefix.c_str(), Or(m.Iou(), "%.4f").c_str());
}

void RunMask(const EvalArgs& args) {
  const auto seq = dataset::Sequence::Open(args.groundtruth);
  const MaskEvaluation m = EvaluateMaskFolder(seq, args.estimate);
  if (args.json) {
    nlohmann::json j{{"images", m.images}, {"missing", m.missing}, {"moving", ToJson(m.moving)}};
    j["sounding"] = m.sounding ? ToJson(*m.sounding) : nlohmann::json(nullptr);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("mask.images %zu\nmask.missing %zu\n", m.images, m.missing);
  if (m.sounding) PrintLines("mask.sounding", *m.sounding);
  PrintLines("mask.moving", m.moving);
}

}  // namespace

void RegisterEvalCommand(CLI::App& app) {
  auto* eval_cmd = app.add_subcommand("eval", "Evaluate estimates against ground truth");
  RequireOneSubcommand(*eval_cmd);

  auto ate_args = std::make_shared<EvalArgs>();
  auto* ate = eval_cmd->add_subcommand("ate", "Absolute trajectory error (TUM evaluate_ate)");
  AddCommonOptions(ate, *ate_args);
  ate->add_option("--align", ate_args->align, "se3 (TUM default), sim3 (monocular) or none")
      ->check(CLI::IsMember({"se3", "sim3", "none"}));
  ate->add_option("--max-diff", ate_args->max_diff_s, "association window in seconds")
      ->check(Positive());
  ate->callback([ate_args] { RunAte(*ate_args); });

  auto rpe_args = std::make_shared<EvalArgs>();
  auto* rpe = eval_cmd->add_subcommand("rpe", "Relative pose error (TUM evaluate_rpe --fixed_delta)");
  AddCommonOptions(rpe, *rpe_args);
  rpe->add_option("--delta", rpe_args->delta, "pair spacing")->check(Positive());
  rpe->add_option("--delta-unit", rpe_args->delta_unit, "s (seconds) or f (frames)")
      ->check(CLI::IsMember({"s", "f"}));
  rpe->callback([rpe_args] { RunRpe(*rpe_args); });

  auto doa_args = std::make_shared<EvalArgs>();
  auto* doa = eval_cmd->add_subcommand("doa", "DOA metrics: MAE, miss and false-alarm rates, OSPA");
  doa->add_option("GT", doa_args->groundtruth, "doa_groundtruth.txt, or a sequence folder holding it")
      ->required()->check(CLI::ExistingPath);
  doa->add_option("EST", doa_args->estimate, "doa.txt (timestamp_s azimuth_deg weight)")
      ->required()->check(CLI::ExistingFile);
  doa->add_option("--gate", doa_args->gate_deg, "assignment gate in degrees (15 is also reported)")
      ->check(CLI::Range(0.001, 180.0));
  doa->add_option("--matches", doa_args->matches,
                  "write every ground-truth direction with the estimate assigned to it at --gate "
                  "(doa_groundtruth.txt's columns and estimate_deg, - where missed)");
  doa->add_flag("--json", doa_args->json, "print one JSON object instead of lines");
  doa->callback([doa_args] { RunDoa(*doa_args); });

  auto mask_args = std::make_shared<EvalArgs>();
  auto* mask = eval_cmd->add_subcommand(
      "mask", "Exclusion masks against the instance masks: precision, recall and IoU for the sounding and the moving objects");
  mask->add_option("SEQ", mask_args->groundtruth, "Sequence folder with mask.txt")->required()->check(CLI::ExistingDirectory);
  mask->add_option("MASKS", mask_args->estimate,
                   "Folder of 8-bit PNGs named by the image's timestamp, e.g. 1000.033333.png (doaslam run --masks); "
                   "an image without one masks nothing")
      ->required();
  mask->add_flag("--json", mask_args->json, "print one JSON object instead of lines");
  mask->callback([mask_args] { RunMask(*mask_args); });
}

}  // namespace doaslam::apps
