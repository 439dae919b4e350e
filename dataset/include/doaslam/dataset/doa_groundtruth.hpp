// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <set>
#include <vector>

namespace doaslam::dataset {

/// One active source at one audio frame, in the array frame (x forward, y left, z up).
struct DoaLabel {
  double t_s = 0.0;
  int source_id = 1;          // the object id of objects.yaml
  double azimuth_deg = 0.0;   // counter-clockwise from +x, in (-180, 180]
  double elevation_deg = 0.0; // above the x-y plane, in [-90, 90]
  double range_m = 0.0;       // distance from the array centre, > 0
  bool operator==(const DoaLabel&) const = default;
};

/// Reads doa_groundtruth.txt: "timestamp source_id azimuth_deg elevation_deg range_m" with
/// non-decreasing timestamps and at most one line per source and timestamp.
std::vector<DoaLabel> ReadDoaGroundTruth(const std::filesystem::path& file);
void WriteDoaGroundTruth(const std::filesystem::path& file, const std::vector<DoaLabel>& labels);

/// The source ids listed at the labelled frame nearest to t_s (`labels` sorted by time, as
/// ReadDoaGroundTruth returns them): the sources heard then. Empty when that frame is more than
/// max_gap_s away (a frame without an active source has no line).
std::set<int> ActiveSourcesAt(const std::vector<DoaLabel>& labels, double t_s, double max_gap_s);

}  // namespace doaslam::dataset
