// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <vector>

namespace doaslam::dataset {

/// One detected source in one DOA output frame (a line of doa.txt).
struct DoaEstimate {
  double t_s = 0.0;          // frame centre
  double azimuth_deg = 0.0;  // array frame, counter-clockwise from +x, in (-180, 180]
  double weight = 0.0;       // the method's confidence (CGMM weight, normalised power, ...)
  bool operator==(const DoaEstimate&) const = default;
};

/// Reads doa.txt: "timestamp_s azimuth_deg weight" per line, timestamps non-decreasing, azimuths
/// in (-180, 180]. Throws InputError "<file>:<line>: ..." otherwise.
std::vector<DoaEstimate> ReadDoaEstimates(const std::filesystem::path& file);

/// Writes doa.txt atomically with exact numbers.
void WriteDoaEstimates(const std::filesystem::path& file, const std::vector<DoaEstimate>& estimates);

}  // namespace doaslam::dataset
