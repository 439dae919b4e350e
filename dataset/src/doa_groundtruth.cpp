// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/doa_groundtruth.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

std::vector<DoaLabel> ReadDoaGroundTruth(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  std::vector<DoaLabel> labels;
  double previous_t_s = -std::numeric_limits<double>::infinity();
  std::set<int> sources_at_t;
  for (const auto& line : detail::DataLines(content)) {
    const auto fields = detail::Fields(line.text);
    if (fields.size() != 5) {
      throw InputError(detail::Where(file, line.number) + "expected 5 numbers (timestamp source_id " +
                       "azimuth_deg elevation_deg range_m), got " + std::to_string(fields.size()));
    }
    DoaLabel label{
        .t_s = detail::ParseFinite(fields[0], file, line.number, "timestamp"),
        .source_id = static_cast<int>(detail::ParseInteger(fields[1], file, line.number, "source_id")),
        .azimuth_deg = detail::ParseFinite(fields[2], file, line.number, "azimuth_deg"),
        .elevation_deg = detail::ParseFinite(fields[3], file, line.number, "elevation_deg"),
        .range_m = detail::ParseFinite(fields[4], file, line.number, "range_m"),
    };
    detail::CheckIncreasing(label.t_s, previous_t_s, true, file, line.number);
    if (label.t_s != previous_t_s) sources_at_t.clear();
    previous_t_s = label.t_s;
    if (!(label.azimuth_deg > -180.0 && label.azimuth_deg <= 180.0)) {
      throw InputError(detail::Where(file, line.number) + "azimuth_deg " + std::string(fields[2]) +
                       " is outside (-180, 180]");
    }
    if (label.elevation_deg < -90.0 || label.elevation_deg > 90.0) {
      throw InputError(detail::Where(file, line.number) + "elevation_deg " +
                       std::string(fields[3]) + " is outside [-90, 90]");
    }
    if (label.range_m <= 0.0) {
      throw InputError(detail::Where(file, line.number) + "range_m " + std::string(fields[4]) +
                       " must be > 0");
    }
    if (!sources_at_t.insert(label.source_id).second) {
      throw InputError(detail::Where(file, line.number) + "source " +
                       std::to_string(label.source_id) + " appears twice at the same timestamp");
    }
    labels.push_back(label);
  }
  return labels;
}

void WriteDoaGroundTruth(const std::filesystem::path& file, const std::vector<DoaLabel>& labels) {
  std::string text = "# timestamp source_id azimuth_deg elevation_deg range_m\n";
  for (const auto& l : labels) {
    text += detail::FormatExact(l.t_s) + " " + std::to_string(l.source_id) + " " +
            detail::FormatExact(l.azimuth_deg) + " " + detail::FormatExact(l.elevation_deg) + " " +
            detail::FormatExact(l.range_m) + "\n";
  }
  detail::WriteFileAtomic(file, text);
}

std::set<int> ActiveSourcesAt(const std::vector<DoaLabel>& labels, double t_s, double max_gap_s) {
  const auto by_time = [](const DoaLabel& l, double t) { return l.t_s < t; };
  auto it = std::lower_bound(labels.begin(), labels.end(), t_s, by_time);
  if (it != labels.begin() && (it == labels.end() || t_s - std::prev(it)->t_s < it->t_s - t_s)) {
    it = std::lower_bound(labels.begin(), labels.end(), std::prev(it)->t_s, by_time);  // its first label
  }
  std::set<int> ids;
  if (it == labels.end() || !(std::abs(it->t_s - t_s) <= max_gap_s)) return ids;
  for (const double frame_s = it->t_s; it != labels.end() && it->t_s == frame_s; ++it) ids.insert(it->source_id);
  return ids;
}

}  // namespace doaslam::dataset
