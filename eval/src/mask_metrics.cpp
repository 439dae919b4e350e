// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/mask_metrics.hpp"

#include <cmath>
#include <string>

#include "doaslam/error.hpp"

namespace doaslam::eval {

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
  for (int r = 0; r < predicted.rows; ++r) {
    const auto* p = predicted.ptr<std::uint8_t>(r);
    const auto* id = instance_ids.ptr<std::uint16_t>(r);
    for (int c = 0; c < predicted.cols; ++c) {
      const bool is_predicted = p[c] != 0;
      const bool is_truth = id[c] != 0 && target_ids.count(id[c]) > 0;
      predicted_px += is_predicted;
      truth_px += is_truth;
      intersection_px += is_predicted && is_truth;
      union_px += is_predicted || is_truth;
    }
  }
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

}  // namespace doaslam::eval
