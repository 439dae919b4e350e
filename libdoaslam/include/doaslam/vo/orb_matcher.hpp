// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Core>

#include "doaslam/vo/frame.hpp"

namespace doaslam::vo {

/// A map point projected into a frame with its search window (ORB-SLAM2 SearchByProjection).
struct ProjectedPoint {
  int point_id = -1;
  Eigen::Vector2d uv;      // predicted undistorted pixel
  double u_right = -1.0;   // predicted virtual-right u, or -1
  int level = 0;           // predicted pyramid level
  double radius_px = 3.0;  // search radius at level 0 (already scaled by the level)
  const Descriptor* descriptor = nullptr;
  std::size_t observations = 0;  // keyframes observing the point
};

/// Projection-matching settings (ALGORITHMS.md §6.3).
struct ProjectionMatchOptions {
  int max_distance = 100;  // Hamming TH_HIGH
  double ratio = 0.8;      // best/second-best ratio when both share an octave; 1 disables it
  int levels_below = 1;    // search from predicted level - levels_below
  int levels_above = 0;    // up to predicted level + levels_above
  std::size_t min_observations_in_mask = 2;  // a keypoint in the exclusion mask matches only
                                             // points observed by this many keyframes

  /// Throws ConfigError unless 0 <= max_distance <= 256, 0 < ratio <= 1 and the level offsets are
  /// >= 0.
  void Validate() const;
};

/// Matches each projected point to the closest keypoint in its window; writes point_of_kp[k] =
/// point_id (the lowest distance wins a contested keypoint) and returns the number of keypoints
/// newly matched. Keypoints holding a point before the call (point_of_kp[k] >= 0) are skipped, and
/// so are the frame's keypoints in the exclusion mask for points with too few observations.
int MatchByProjection(const Frame& frame, const std::vector<ProjectedPoint>& points,
                      const ProjectionMatchOptions& options, std::vector<int>& point_of_kp);

/// Brute-force Hamming matching with the ratio test; returns (query, train) index pairs, each
/// train index at most once (the lowest distance wins). When `query_in_mask` is given (one flag per
/// query), a flagged query is compared only with the train entries flagged in `train_confirmed`
/// (one per train entry), before the ratio test and the assignment; InputError for other sizes.
std::vector<std::pair<int, int>> MatchByDescriptor(const std::vector<Descriptor>& query,
                                                   const std::vector<Descriptor>& train,
                                                   double ratio, int max_distance,
                                                   const std::vector<bool>& query_in_mask = {},
                                                   const std::vector<bool>& train_confirmed = {});

}  // namespace doaslam::vo
