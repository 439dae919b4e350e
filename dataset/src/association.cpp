// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/association.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "doaslam/error.hpp"

namespace doaslam::dataset {

void AssociationOptions::Validate() const {
  constexpr const char* kOwner = "AssociationOptions";
  DOASLAM_CHECK_OPTION(kOwner, max_difference_s,
                       std::isfinite(max_difference_s) && max_difference_s > 0);
  DOASLAM_CHECK_OPTION(kOwner, offset_s, std::isfinite(offset_s));
}

std::vector<IndexPair> AssociateTimestamps(const std::vector<double>& first_t_s,
                                           const std::vector<double>& second_t_s,
                                           const AssociationOptions& options) {
  options.Validate();
  // candidate pairs inside the window, found with a sliding lower bound (both lists are sorted)
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  std::size_t lo = 0;
  for (std::size_t i = 0; i < first_t_s.size(); ++i) {
    while (lo < second_t_s.size() &&
           second_t_s[lo] + options.offset_s <= first_t_s[i] - options.max_difference_s) {
      ++lo;
    }
    for (std::size_t j = lo; j < second_t_s.size(); ++j) {
      const double diff = first_t_s[i] - (second_t_s[j] + options.offset_s);
      if (diff <= -options.max_difference_s) break;
      if (std::abs(diff) < options.max_difference_s) candidates.emplace_back(std::abs(diff), i, j);
    }
  }

  // greedy acceptance by increasing difference (ties broken by index, deterministically)
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> used_first(first_t_s.size(), false);
  std::vector<bool> used_second(second_t_s.size(), false);
  std::vector<IndexPair> pairs;
  for (const auto& [diff, i, j] : candidates) {
    if (used_first[i] || used_second[j]) continue;
    used_first[i] = used_second[j] = true;
    pairs.push_back({i, j});
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const IndexPair& a, const IndexPair& b) { return a.first < b.first; });
  return pairs;
}

}  // namespace doaslam::dataset
