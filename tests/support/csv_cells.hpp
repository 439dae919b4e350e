// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The comma-separated cells of one line of a CSV without quoting (the --stats files).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace doaslam::testing {

inline std::vector<std::string> CsvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream fields(line);
  for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace doaslam::testing
