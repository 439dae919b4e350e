// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <cstddef>
#include <vector>

namespace doaslam::eval {

/// Summary of a list of errors with the TUM/evo definitions: rmse = sqrt(mean(e^2)); median as
/// numpy (mean of the two middle values for an even count); std is the population deviation
/// (ddof 0); sse = sum(e^2).
struct ErrorStatistics {
  double rmse = 0.0, mean = 0.0, median = 0.0, std = 0.0, min = 0.0, max = 0.0, sse = 0.0;
  std::size_t count = 0;
};

/// Throws InputError for an empty list or a non-finite error.
ErrorStatistics ComputeStatistics(std::vector<double> errors);

/// Median (numpy's) of the steps t_s[i] - t_s[i-1] of a list of stamps with at least 2 entries.
double MedianStep_s(const std::vector<double>& t_s);

}  // namespace doaslam::eval
