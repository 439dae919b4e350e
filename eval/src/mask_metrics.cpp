// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/mask_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "doaslam/error.hpp"

namespace doaslam::eval {

namespace {

// CV_8U, 255 where `instance_ids` (CV_16U) holds one of `ids`; instance 0 is the background and
// ids outside [1, 65535] mark nothing
cv::Mat PixelsOf(const cv::Mat& instance_ids, const std::set<int>& ids) {
  cv::Mat pixels(instance_ids.size(), CV_8UC1, cv::Scalar(0));
  for (int id : ids) {
    if (id > 0 && id <= 0xffff) pixels |= instance_ids == id;
  }
  return pixels;
}

}  // namespace

void MaskScores::Add(const cv::Mat& predicted, const cv::Mat& instance_ids,
                     const std::set<int>& target_ids) {
  if (predicted.type() != CV_8UC1 || instance_ids.type() != CV_16UC1) {
    throw InputError("mask scoring needs an 8-bit predicted mask and a 16-bit instance mask");
  }
  if (predicted.size() != instance_ids.size()) {
    throw InputError("predicted mask is " + std::to_string(predicted.cols) + "x" +
                     std::to_string(predicted.rows) + " but the instance mask is " +
                     std::to_string(instance_ids.cols) + "x" + std::to_string(instance_ids.rows));
  }
  // whole-image comparisons and counts, which OpenCV vectorises
  const cv::Mat truth = PixelsOf(instance_ids, target_ids);
  const cv::Mat is_predicted = predicted != 0;
  predicted_px += static_cast<std::size_t>(cv::countNonZero(is_predicted));
  truth_px += static_cast<std::size_t>(cv::countNonZero(truth));
  intersection_px += static_cast<std::size_t>(cv::countNonZero(is_predicted & truth));
  union_px += static_cast<std::size_t>(cv::countNonZero(is_predicted | truth));
}

std::pair<std::size_t, std::size_t> CountOnMovingObjects(const std::vector<cv::Point2f>& points_px,
                                                         const cv::Mat& instance_ids) {
  if (instance_ids.type() != CV_16UC1) throw InputError("instance mask must be 16-bit");
  std::size_t on_moving = 0, counted = 0;
  for (const auto& p : points_px) {
    const int c = static_cast<int>(std::lround(p.x));
    const int r = static_cast<int>(std::lround(p.y));
    if (r < 0 || c < 0 || r >= instance_ids.rows || c >= instance_ids.cols) continue;
    ++counted;
    on_moving += instance_ids.at<std::uint16_t>(r, c) != 0;
  }
  return {on_moving, counted};
}

std::set<int> StaticObjectIds(const std::map<int, Trajectory>& object_trajectories, double max_offset_m,
                              double max_rotation_deg) {
  const double max_rotation_rad = max_rotation_deg * std::numbers::pi / 180.0;
  std::set<int> still;
  for (const auto& [id, trajectory] : object_trajectories) {
    if (trajectory.empty()) continue;
    const Eigen::Isometry3d first_from_world = trajectory.front().world_from_body.inverse();
    const bool moves = std::any_of(trajectory.begin(), trajectory.end(), [&](const StampedPose& p) {
      const Eigen::Isometry3d first_from_now = first_from_world * p.world_from_body;
      return first_from_now.translation().norm() > max_offset_m ||
             Eigen::AngleAxisd(first_from_now.rotation()).angle() > max_rotation_rad;
    });
    if (!moves) still.insert(id);
  }
  return still;
}

cv::Mat WithoutObjects(const cv::Mat& instance_ids, const std::set<int>& ids) {
  if (instance_ids.type() != CV_16UC1) throw InputError("instance mask must be 16-bit");
  cv::Mat out = instance_ids.clone();
  out.setTo(0, PixelsOf(instance_ids, ids));
  return out;
}

}  // namespace doaslam::eval
