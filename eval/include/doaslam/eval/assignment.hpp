// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Core>

namespace doaslam::eval {

/// Minimum-cost assignment of rows to columns (Hungarian method, Kuhn 1955 / Munkres 1957).
/// cost is n_rows x n_cols (any shape); every row of the smaller side is assigned. Returns, per
/// row, the assigned column or -1.
std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost);

}  // namespace doaslam::eval
