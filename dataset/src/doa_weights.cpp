// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/doa_weights.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

namespace {

constexpr std::string_view kHeaderStart = "timestamp_s,";

std::string FirstLine(std::string_view content) { return std::string(content.substr(0, content.find('\n'))); }

std::string FormatFloat(float value) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  DOASLAM_ASSERT(ec == std::errc(), "to_chars cannot fail on a 32-byte buffer");
  return std::string(buffer, ptr);
}

}  // namespace

DoaWeightTableBuilder::DoaWeightTableBuilder(const Eigen::VectorXd& azimuth_rad) {
  for (Eigen::Index i = 0; i < azimuth_rad.size(); ++i) {
    const double deg = azimuth_rad[i] * 180.0 / std::numbers::pi;
    azimuth_deg_.push_back(std::round(deg * 1e6) / 1e6 + 0.0);  // +0.0 clears -0
  }
}

void DoaWeightTableBuilder::Add(double t_s, const Eigen::VectorXf& weights) {
  DOASLAM_ASSERT(weights.size() == static_cast<Eigen::Index>(azimuth_deg_.size()), "one weight per candidate");
  t_s_.push_back(t_s);
  values_.insert(values_.end(), weights.data(), weights.data() + weights.size());
}

DoaWeightTable DoaWeightTableBuilder::Build() const {
  return {.azimuth_deg = azimuth_deg_,
          .t_s = t_s_,
          .weights = Eigen::Map<const Eigen::MatrixXf>(values_.data(), static_cast<Eigen::Index>(azimuth_deg_.size()),
                                                       static_cast<Eigen::Index>(t_s_.size()))};
}

bool IsDoaWeightTable(const std::filesystem::path& file) {
  return detail::ReadFirstLine(file).starts_with(kHeaderStart);
}

DoaWeightTable ReadDoaWeightTable(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  std::string header = FirstLine(content);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (!header.starts_with(kHeaderStart)) {
    throw InputError(detail::Where(file, 1) + "expected the header 'timestamp_s,<azimuth_deg>,...' of a DOA weight map");
  }
  DoaWeightTable table;
  const auto columns = detail::Fields(header);
  for (std::size_t c = 1; c < columns.size(); ++c) {
    table.azimuth_deg.push_back(detail::ParseFinite(columns[c], file, 1, "azimuth of column " + std::to_string(c + 1)));
  }
  if (table.azimuth_deg.size() < 3) {
    throw InputError(detail::Where(file, 1) + "expected at least 3 azimuth columns, got " +
                     std::to_string(table.azimuth_deg.size()));
  }
  const std::size_t n = table.azimuth_deg.size();
  std::vector<float> values;
  double previous_t_s = -std::numeric_limits<double>::infinity();
  const std::size_t header_end = content.find('\n');
  const std::string_view rows =
      header_end == std::string::npos ? std::string_view() : std::string_view(content).substr(header_end + 1);
  for (auto line : detail::DataLines(rows)) {
    ++line.number;  // counted from the line after the header
    const auto v = detail::ParseNumbers(line, file, n + 1);
    detail::CheckIncreasing(v[0], previous_t_s, false, file, line.number);
    previous_t_s = v[0];
    table.t_s.push_back(v[0]);
    for (std::size_t c = 1; c <= n; ++c) {
      if (!(v[c] >= 0.0) || v[c] > std::numeric_limits<float>::max()) {
        throw InputError(detail::Where(file, line.number) + "weight of column " + std::to_string(c + 1) + " is " +
                         detail::FormatExact(v[c]) + "; weights must be >= 0");
      }
      values.push_back(static_cast<float>(v[c]));
    }
  }
  table.weights = Eigen::Map<const Eigen::MatrixXf>(values.data(), static_cast<Eigen::Index>(n),
                                                    static_cast<Eigen::Index>(table.t_s.size()));
  return table;
}

void WriteDoaWeightTable(const std::filesystem::path& file, const DoaWeightTable& table) {
  DOASLAM_ASSERT(table.weights.rows() == static_cast<Eigen::Index>(table.azimuth_deg.size()) &&
                     table.weights.cols() == static_cast<Eigen::Index>(table.t_s.size()),
                 "weight table shape");
  std::string text = "timestamp_s";
  for (double a : table.azimuth_deg) text += "," + detail::FormatExact(a);
  text += "\n";
  for (std::size_t j = 0; j < table.t_s.size(); ++j) {
    text += detail::FormatExact(table.t_s[j]);
    for (Eigen::Index i = 0; i < table.weights.rows(); ++i) {
      text += "," + FormatFloat(table.weights(i, static_cast<Eigen::Index>(j)));
    }
    text += "\n";
  }
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
