// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <map>
#include <optional>
#include <set>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::eval {

/// Pixel counts of a predicted mask against the ground-truth pixels of chosen objects, summed over
/// frames. Ratios are defined only when their denominator is non-zero.
struct MaskScores {
  std::size_t predicted_px = 0;     // pixels the prediction marks
  std::size_t truth_px = 0;         // pixels of the target objects
  std::size_t intersection_px = 0;  // both
  std::size_t union_px = 0;         // either

  /// nullopt when nothing is predicted, without target pixels, or when both are empty.
  std::optional<double> Precision() const { return Ratio(intersection_px, predicted_px); }
  std::optional<double> Recall() const { return Ratio(intersection_px, truth_px); }
  std::optional<double> Iou() const { return Ratio(intersection_px, union_px); }

  /// Adds one frame: `predicted` is CV_8U (non-zero = masked), `instance_ids` CV_16U (mask/*.png);
  /// pixels whose id is in `target_ids` are the truth. Throws InputError on size or type mismatch.
  void Add(const cv::Mat& predicted, const cv::Mat& instance_ids, const std::set<int>& target_ids);
  /// Adds the counts of other frames.
  void Add(const MaskScores& other) {
    predicted_px += other.predicted_px;
    truth_px += other.truth_px;
    intersection_px += other.intersection_px;
    union_px += other.union_px;
  }

 private:
  static std::optional<double> Ratio(std::size_t num, std::size_t den) {
    if (den == 0) return std::nullopt;
    return static_cast<double>(num) / static_cast<double>(den);
  }
};

/// Share of `points_px` (e.g. the odometry's inlier keypoints) that lie on a moving object
/// (instance id != 0). Points outside the image are ignored. Returns {on_moving, counted}.
std::pair<std::size_t, std::size_t> CountOnMovingObjects(const std::vector<cv::Point2f>& points_px,
                                                         const cv::Mat& instance_ids);

/// The objects that never move: every pose of the trajectory lies within `max_offset_m` and
/// `max_rotation_deg` of its first (an object without poses may move). A parked robot is static scene to the odometry, so it is
/// neither in the vo+oracle mask nor counted by CountOnMovingObjects (apply WithoutObjects).
std::set<int> StaticObjectIds(const std::map<int, Trajectory>& object_trajectories, double max_offset_m = 0.01,
                              double max_rotation_deg = 1.0);

/// `instance_ids` (CV_16U) with the pixels of `ids` set to 0, the static scene.
cv::Mat WithoutObjects(const cv::Mat& instance_ids, const std::set<int>& ids);

}  // namespace doaslam::eval
