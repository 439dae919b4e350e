// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/tum_list.hpp"

#include <limits>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

std::vector<StampedPath> ReadTumList(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  std::vector<StampedPath> entries;
  double previous_t_s = -std::numeric_limits<double>::infinity();
  for (const auto& line : detail::DataLines(content)) {
    const auto fields = detail::Fields(line.text);
    if (fields.size() != 2) {
      throw InputError(detail::Where(file, line.number) + "expected 'timestamp path', got " +
                       std::to_string(fields.size()) + " field(s)");
    }
    const double t_s = detail::ParseFinite(fields[0], file, line.number, "timestamp");
    detail::CheckIncreasing(t_s, previous_t_s, false, file, line.number);
    previous_t_s = t_s;
    entries.push_back({t_s, std::string(fields[1])});
  }
  return entries;
}

void WriteTumList(const std::filesystem::path& file, const std::string& header,
                  const std::vector<StampedPath>& entries) {
  std::string text = "# " + header + "\n# timestamp filename\n";
  for (const auto& e : entries) text += detail::FormatExact(e.t_s) + " " + e.path + "\n";
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
