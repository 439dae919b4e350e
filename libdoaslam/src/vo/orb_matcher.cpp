// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Descriptor matching for tracking: projection search (ORB-SLAM2 ORBmatcher, ALGORITHMS.md §6.3)
// and a brute-force fallback for reinitialisation and relocalisation (ALGORITHMS.md §6.3).
#include "doaslam/vo/orb_matcher.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "doaslam/error.hpp"

namespace doaslam::vo {

void ProjectionMatchOptions::Validate() const {
  DOASLAM_CHECK_RANGE("ProjectionMatchOptions", max_distance, 0, 256);
  DOASLAM_CHECK_OPTION("ProjectionMatchOptions", ratio, ratio > 0.0 && ratio <= 1.0);
  DOASLAM_CHECK_OPTION("ProjectionMatchOptions", levels_below, levels_below >= 0);
  DOASLAM_CHECK_OPTION("ProjectionMatchOptions", levels_above, levels_above >= 0);
}

int MatchByProjection(const Frame& frame, const std::vector<ProjectedPoint>& points,
                      const ProjectionMatchOptions& options, std::vector<int>& point_of_kp) {
  options.Validate();
  int matches = 0;
  std::vector<int> best_dist_of_kp(frame.Size(), std::numeric_limits<int>::max());
  for (const ProjectedPoint& p : points) {
    const int min_level = std::max(0, p.level - options.levels_below);
    const int max_level = p.level + options.levels_above;
    const std::vector<int> cands =
        frame.FeaturesInArea(p.uv.x(), p.uv.y(), p.radius_px, min_level, max_level);
    int best = std::numeric_limits<int>::max();
    int second = std::numeric_limits<int>::max();
    int best_idx = -1;
    int best_level = -1;
    int second_level = -1;
    const bool unconfirmed = p.observations < options.min_observations_in_mask;
    for (int k : cands) {
      const auto ku = static_cast<std::size_t>(k);
      // keypoints matched before this call keep their point
      if (point_of_kp[ku] >= 0 && best_dist_of_kp[ku] == std::numeric_limits<int>::max()) continue;
      if (unconfirmed && frame.in_mask[ku]) continue;
      // the virtual-right coordinate must agree as well when both sides have depth
      if (p.u_right >= 0.0 && frame.u_right[ku] >= 0.0 &&
          std::abs(p.u_right - frame.u_right[ku]) > p.radius_px) {
        continue;
      }
      const int d = HammingDistance(*p.descriptor, frame.descriptors[ku]);
      if (d < best) {
        second = best;
        second_level = best_level;
        best = d;
        best_idx = k;
        best_level = frame.octave[ku];
      } else if (d < second) {
        second = d;
        second_level = frame.octave[ku];
      }
    }
    if (best_idx < 0 || best > options.max_distance) continue;
    const bool same_octave = best_level == second_level;
    if (same_octave && second != std::numeric_limits<int>::max() && best > options.ratio * second) {
      continue;
    }
    const auto bu = static_cast<std::size_t>(best_idx);
    if (best < best_dist_of_kp[bu]) {
      if (best_dist_of_kp[bu] == std::numeric_limits<int>::max()) ++matches;
      best_dist_of_kp[bu] = best;
      point_of_kp[bu] = p.point_id;
    }
  }
  return matches;
}

std::vector<std::pair<int, int>> MatchByDescriptor(const std::vector<Descriptor>& query,
                                                   const std::vector<Descriptor>& train,
                                                   double ratio, int max_distance,
                                                   const std::vector<bool>& query_in_mask,
                                                   const std::vector<bool>& train_confirmed) {
  if (!query_in_mask.empty() &&
      (query_in_mask.size() != query.size() || train_confirmed.size() != train.size())) {
    throw InputError("MatchByDescriptor: " + std::to_string(query_in_mask.size()) +
                     " mask flags for " + std::to_string(query.size()) + " queries, " +
                     std::to_string(train_confirmed.size()) + " confirmed flags for " +
                     std::to_string(train.size()) + " train entries");
  }
  std::vector<int> query_of_train(train.size(), -1);
  std::vector<int> dist_of_train(train.size(), std::numeric_limits<int>::max());
  for (std::size_t q = 0; q < query.size(); ++q) {
    int best = std::numeric_limits<int>::max();
    int second = std::numeric_limits<int>::max();
    int best_t = -1;
    const bool restricted = !query_in_mask.empty() && query_in_mask[q];
    for (std::size_t t = 0; t < train.size(); ++t) {
      if (restricted && !train_confirmed[t]) continue;
      const int d = HammingDistance(query[q], train[t]);
      if (d < best) {
        second = best;
        best = d;
        best_t = static_cast<int>(t);
      } else if (d < second) {
        second = d;
      }
    }
    if (best_t < 0 || best > max_distance || best > ratio * second) continue;
    const auto tu = static_cast<std::size_t>(best_t);
    if (best < dist_of_train[tu]) {
      dist_of_train[tu] = best;
      query_of_train[tu] = static_cast<int>(q);
    }
  }
  std::vector<std::pair<int, int>> out;
  for (std::size_t t = 0; t < train.size(); ++t) {
    if (query_of_train[t] >= 0) out.emplace_back(query_of_train[t], static_cast<int>(t));
  }
  return out;
}

}  // namespace doaslam::vo
