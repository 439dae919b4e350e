// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// An independent reference for timestamp association (TUM's associate.py), for the dataset tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <vector>

#include "doaslam/dataset/association.hpp"

namespace doaslam::testing {

/// associate.py, transcribed literally: every pair with |a - (b + offset)| < max_diff, sorted by
/// difference, accepted greedily one to one; the result sorted by the index into a.
inline std::vector<dataset::IndexPair> ReferenceAssociate(const std::vector<double>& a,
                                                          const std::vector<double>& b,
                                                          double max_diff, double offset) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> all;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double d = std::abs(a[i] - (b[j] + offset));
      if (d < max_diff) all.emplace_back(d, i, j);
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<dataset::IndexPair> out;
  std::vector<bool> used_a(a.size()), used_b(b.size());
  for (auto [d, i, j] : all) {
    if (used_a[i] || used_b[j]) continue;
    used_a[i] = used_b[j] = true;
    out.push_back({i, j});
  }
  std::sort(out.begin(), out.end(), [](auto x, auto y) { return x.first < y.first; });
  return out;
}

}  // namespace doaslam::testing
