// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The check every step makes of the depth image it is given (fusion, MakeFrame).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "doaslam/error.hpp"
#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam::detail {

/// Throws InputError "<owner>: depth must be CV_32F metres of WxH, got ..." unless `depth_m` is a
/// single-channel float image of the camera's size.
inline void RequireDepthOfCamera(const cv::Mat& depth_m, const PinholeCamera& cam, const std::string& owner) {
  if (depth_m.type() == CV_32FC1 && depth_m.rows == cam.height && depth_m.cols == cam.width) return;
  throw InputError(owner + ": depth must be CV_32F metres of " + std::to_string(cam.width) + "x" +
                   std::to_string(cam.height) + ", got " + std::to_string(depth_m.cols) + "x" +
                   std::to_string(depth_m.rows) + (depth_m.type() == CV_32FC1 ? "" : " of another type"));
}

}  // namespace doaslam::detail
