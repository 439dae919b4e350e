// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "doaslam/error.hpp"

namespace doaslam::eval {

ErrorStatistics ComputeStatistics(std::vector<double> errors) {
  if (errors.empty()) throw InputError("no errors to summarise (no matched pairs)");
  for (double e : errors) {
    if (!std::isfinite(e)) throw InputError("a non-finite error value reached the statistics");
  }
  std::sort(errors.begin(), errors.end());
  const auto n = static_cast<double>(errors.size());
  ErrorStatistics s;
  s.count = errors.size();
  s.sse = std::accumulate(errors.begin(), errors.end(), 0.0, [](double a, double e) { return a + e * e; });
  s.mean = std::accumulate(errors.begin(), errors.end(), 0.0) / n;
  if (!std::isfinite(s.sse)) {
    throw InputError("the errors (largest " + ::doaslam::detail::ValueToString(errors.back()) +
                     ") overflow their sum of squares");
  }
  s.rmse = std::sqrt(s.sse / n);
  const std::size_t mid = errors.size() / 2;
  s.median = errors.size() % 2 ? errors[mid] : 0.5 * (errors[mid - 1] + errors[mid]);
  double var = 0.0;
  for (double e : errors) var += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(var / n);
  s.min = errors.front();
  s.max = errors.back();
  return s;
}

double MedianStep_s(const std::vector<double>& t_s) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < t_s.size(); ++i) steps.push_back(t_s[i] - t_s[i - 1]);
  return ComputeStatistics(std::move(steps)).median;
}

}  // namespace doaslam::eval
