// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "cli_util.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "progress_bar.hpp"

namespace doaslam::apps {

std::string Fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

int DefaultThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

double MedianInterval_s(const std::vector<double>& t_s) {
  if (t_s.size() < 2) return 0.0;
  std::vector<double> dt;
  for (std::size_t i = 1; i < t_s.size(); ++i) dt.push_back(t_s[i] - t_s[i - 1]);
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

void GenerateWithProgress(const dataset::Scenario& scenario, const std::filesystem::path& dir,
                          sim::GenerateOptions options) {
  ProgressBar bar("simulate " + scenario.name, static_cast<std::size_t>(sim::NumFrames(scenario)));
  options.progress = [&bar](int done, int) { bar.Update(static_cast<std::size_t>(done)); };
  sim::GenerateSequence(scenario, dir, options);
}

}  // namespace doaslam::apps
