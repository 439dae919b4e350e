// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "cli_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "doaslam/dataset/text_file.hpp"
#include "doaslam/error.hpp"
#include "progress_bar.hpp"

namespace doaslam::apps {

std::string Fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

namespace {

CLI::Validator Compare(const std::string& rule, const std::function<bool(double)>& ok) {
  return CLI::Validator(
      [rule, ok](std::string& text) -> std::string {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(value)) {
          return "expected a number, got '" + text + "'";
        }
        return ok(value) ? std::string() : "must be " + rule + ", got " + text;
      },
      rule);
}

}  // namespace

CLI::Validator Positive() {
  return Compare("> 0", [](double v) { return v > 0.0; });
}

CLI::Validator NonNegative() {
  return Compare(">= 0", [](double v) { return v >= 0.0; });
}

CLI::Validator Finite() {
  return Compare("finite", [](double) { return true; });
}

CLI::Validator AtLeast(double minimum) {
  return Compare(">= " + Fmt("%g", minimum), [minimum](double v) { return v >= minimum; });
}

CLI::Validator InRange(double lo, double hi) {
  return Compare("in [" + Fmt("%g", lo) + ", " + Fmt("%g", hi) + "]",
                 [lo, hi](double v) { return v >= lo && v <= hi; });
}

void RequireOneSubcommand(CLI::App& app) {
  app.require_subcommand(0, 1);
  app.final_callback([&app] {
    if (app.get_subcommands().empty()) throw CLI::RequiredError("A subcommand");
  });
}

void CreateOutputFolder(const std::filesystem::path& dir, const std::string& option) {
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir)) {
    throw InputError(option + " " + dir.string() + ": exists and is not a folder");
  }
  std::filesystem::create_directories(dir);
}

void RequireOutputFiles(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    if (const auto why = dataset::UnwritableFileReason(path)) {
      throw InputError(option + " " + path + ": " + *why);
    }
  }
}

void RefuseOutputsInto(const dataset::Sequence& seq,
                       const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (const auto& [option, path] : outputs) {
    if (!path.empty() && seq.Owns(path)) {
      throw InputError(option + " " + path + ": would write over the input sequence '" +
                       seq.Dir().string() +
                       "' (its own files and image folders are never outputs); choose another "
                       "path");
    }
  }
}

int DefaultThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

double MedianInterval_s(const std::vector<double>& t_s) {
  if (t_s.size() < 2) return 0.0;
  std::vector<double> dt;
  for (std::size_t i = 1; i < t_s.size(); ++i) dt.push_back(t_s[i] - t_s[i - 1]);
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

double ImageInterval_s(const std::vector<double>& t_s) {
  const double median_s = MedianInterval_s(t_s);
  return median_s > 0.0 ? median_s : 1.0 / 30.0;
}

void GenerateWithProgress(const dataset::Scenario& scenario, const std::filesystem::path& dir,
                          sim::GenerateOptions options) {
  ProgressBar bar("simulate " + scenario.name, static_cast<std::size_t>(sim::NumFrames(scenario)));
  options.progress = [&bar](int done, int) { bar.Update(static_cast<std::size_t>(done)); };
  options.warning = [](const std::string& text) { std::cerr << "warning: " << text << "\n"; };
  sim::GenerateSequence(scenario, dir, options);
}

}  // namespace doaslam::apps
