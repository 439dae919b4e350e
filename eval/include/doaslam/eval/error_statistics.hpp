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

}  // namespace doaslam::eval
