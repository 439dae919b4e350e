// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <cstddef>
#include <vector>

namespace doaslam::dataset {

struct AssociationOptions {
  double max_difference_s = 0.02;  // pairs need |a - (b + offset)| < max_difference_s (strict)
  double offset_s = 0.0;           // added to the second list's timestamps

  /// Throws ConfigError: max_difference_s must be finite and > 0, offset_s finite.
  void Validate() const;
};

struct IndexPair {
  std::size_t first = 0;   // index into the first list
  std::size_t second = 0;  // index into the second list
  bool operator==(const IndexPair&) const = default;
};

/// The TUM benchmark's associate.py rule: all candidate pairs within the window, accepted greedily
/// by increasing |difference| when neither timestamp is used yet; one-to-one; result sorted by the
/// first list. Both inputs must be sorted ascending.
std::vector<IndexPair> AssociateTimestamps(const std::vector<double>& first_t_s,
                                           const std::vector<double>& second_t_s,
                                           const AssociationOptions& options = {});

}  // namespace doaslam::dataset
