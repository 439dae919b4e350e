// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace doaslam::dataset {

/// One line of a TUM image list (rgb.txt, depth.txt, mask.txt): "timestamp path".
struct StampedPath {
  double t_s = 0.0;
  std::string path;  // relative to the sequence folder, as written in the list
  bool operator==(const StampedPath&) const = default;
};

/// Reads a TUM image list. Throws InputError "<file>:<line>: ..." for a line that is not
/// "timestamp path", a non-finite timestamp, or timestamps that do not strictly increase.
std::vector<StampedPath> ReadTumList(const std::filesystem::path& file);

/// Writes a TUM image list with `header` as the first comment line and exact timestamps.
void WriteTumList(const std::filesystem::path& file, const std::string& header,
                  const std::vector<StampedPath>& entries);

}  // namespace doaslam::dataset
