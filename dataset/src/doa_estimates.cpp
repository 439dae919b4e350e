// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/doa_estimates.hpp"

#include <limits>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

std::vector<DoaEstimate> ReadDoaEstimates(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  std::vector<DoaEstimate> estimates;
  double previous_t_s = -std::numeric_limits<double>::infinity();
  for (const auto& line : detail::DataLines(content)) {
    const auto v = detail::ParseNumbers(line, file, 3);
    detail::CheckIncreasing(v[0], previous_t_s, true, file, line.number);
    previous_t_s = v[0];
    if (!(v[1] > -180.0 && v[1] <= 180.0)) {
      throw InputError(detail::Where(file, line.number) + "azimuth_deg " + detail::FormatExact(v[1]) +
                       " is outside (-180, 180]");
    }
    estimates.push_back({v[0], v[1], v[2]});
  }
  return estimates;
}

void WriteDoaEstimates(const std::filesystem::path& file, const std::vector<DoaEstimate>& estimates) {
  std::string text = "# timestamp_s azimuth_deg weight\n";
  for (const auto& e : estimates) {
    text += detail::FormatExact(e.t_s) + " " + detail::FormatExact(e.azimuth_deg) + " " +
            detail::FormatExact(e.weight) + "\n";
  }
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
