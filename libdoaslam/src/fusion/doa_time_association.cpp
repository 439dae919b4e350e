// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/doa_time_association.hpp"

#include <algorithm>
#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam {

std::string ToString(DoaAssociation mode) { return mode == DoaAssociation::kNearest ? "nearest" : "union"; }

DoaAssociation ParseDoaAssociation(const std::string& text) {
  if (text == "nearest") return DoaAssociation::kNearest;
  if (text == "union") return DoaAssociation::kUnion;
  throw InputError("DOA association '" + text + "': expected nearest or union");
}

std::vector<std::size_t> SelectDoaFrames(const std::vector<double>& doa_t_s, double image_t_s,
                                         double image_interval_s, DoaAssociation mode) {
  if (!(image_interval_s > 0.0)) {
    throw InputError("SelectDoaFrames: image_interval_s must be > 0, got " + std::to_string(image_interval_s));
  }
  std::vector<std::size_t> selected;
  if (doa_t_s.empty()) return selected;
  // nearest frame
  const auto it = std::lower_bound(doa_t_s.begin(), doa_t_s.end(), image_t_s);
  std::size_t nearest = static_cast<std::size_t>(it - doa_t_s.begin());
  if (nearest == doa_t_s.size() ||
      (nearest > 0 && image_t_s - doa_t_s[nearest - 1] <= doa_t_s[nearest] - image_t_s)) {
    --nearest;
  }
  if (std::abs(doa_t_s[nearest] - image_t_s) > image_interval_s) return selected;
  if (mode == DoaAssociation::kUnion) {
    const double half = 0.5 * image_interval_s;
    auto first = std::lower_bound(doa_t_s.begin(), doa_t_s.end(), image_t_s - half);
    for (auto f = first; f != doa_t_s.end() && *f < image_t_s + half; ++f) {
      selected.push_back(static_cast<std::size_t>(f - doa_t_s.begin()));
    }
  }
  if (selected.empty()) selected.push_back(nearest);
  return selected;
}

}  // namespace doaslam
