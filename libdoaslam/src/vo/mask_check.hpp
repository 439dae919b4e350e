// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The check of an exclusion mask before anything reads it (OrbExtractor::Extract,
// RgbdOdometry::Track).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "doaslam/error.hpp"

namespace doaslam::detail {

/// Throws InputError "<owner>: exclusion mask must be CV_8UC1 of WxH, got WxH of OpenCV type T"
/// unless `mask` is empty or a single-channel 8-bit image of `size`.
inline void RequireExclusionMask(const cv::Mat& mask, cv::Size size, const std::string& owner) {
  if (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == size)) return;
  throw InputError(owner + ": exclusion mask must be CV_8UC1 of " + std::to_string(size.width) +
                   "x" + std::to_string(size.height) + ", got " + std::to_string(mask.cols) + "x" +
                   std::to_string(mask.rows) + " of OpenCV type " + std::to_string(mask.type()));
}

}  // namespace doaslam::detail
