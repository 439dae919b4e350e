// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/frame.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <opencv2/calib3d.hpp>

#include "../geometry/depth_check.hpp"

namespace doaslam::vo {

namespace {

cv::Mat CameraMatrix(const PinholeCamera& camera) {
  return (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
}

cv::Mat DistortionVector(const PinholeCamera& camera) {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[static_cast<std::size_t>(i)];
  return d;
}

// undistorted pixel coordinates of `pts` (in place)
void Undistort(const PinholeCamera& camera, std::vector<cv::Point2f>& pts) {
  if (!camera.HasDistortion() || pts.empty()) return;
  const cv::Mat K = CameraMatrix(camera);
  cv::undistortPoints(pts, pts, K, DistortionVector(camera), cv::noArray(), K);
}

}  // namespace

int HammingDistance(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (std::size_t i = 0; i < 32; i += 8) {
    std::uint64_t x = 0;
    std::uint64_t y = 0;
    std::memcpy(&x, a.data() + i, 8);
    std::memcpy(&y, b.data() + i, 8);
    d += std::popcount(x ^ y);
  }
  return d;
}

std::vector<int> Frame::FeaturesInArea(double u, double v, double radius_px, int min_level,
                                       int max_level) const {
  std::vector<int> out;
  const double cell_w = (max_u - min_u) / kGridCols;
  const double cell_h = (max_v - min_v) / kGridRows;
  const int c0 = std::max(0, static_cast<int>(std::floor((u - radius_px - min_u) / cell_w)));
  const int c1 =
      std::min(kGridCols - 1, static_cast<int>(std::floor((u + radius_px - min_u) / cell_w)));
  const int r0 = std::max(0, static_cast<int>(std::floor((v - radius_px - min_v) / cell_h)));
  const int r1 =
      std::min(kGridRows - 1, static_cast<int>(std::floor((v + radius_px - min_v) / cell_h)));
  const double r2 = radius_px * radius_px;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      for (int i : grid[static_cast<std::size_t>(r * kGridCols + c)]) {
        const int level = octave[static_cast<std::size_t>(i)];
        if (level < min_level || (max_level >= 0 && level > max_level)) continue;
        if ((uv[static_cast<std::size_t>(i)] - Eigen::Vector2d(u, v)).squaredNorm() > r2) continue;
        out.push_back(i);
      }
    }
  }
  return out;
}

Frame MakeFrame(OrbFeatures features, const cv::Mat& depth_m, const PinholeCamera& camera,
                double bf, double t_s) {
  detail::RequireDepthOfCamera(depth_m, camera, "MakeFrame");
  const std::size_t n = features.keypoints.size();
  if (features.in_mask.size() != n || static_cast<std::size_t>(features.descriptors.rows) != n ||
      (n > 0 && (features.descriptors.type() != CV_8UC1 || features.descriptors.cols != 32))) {
    throw InputError("MakeFrame: " + std::to_string(n) + " keypoints need as many mask flags (" +
                     std::to_string(features.in_mask.size()) +
                     " given) and 32-byte descriptor rows (" +
                     std::to_string(features.descriptors.rows) + " given)");
  }
  Frame f;
  f.t_s = t_s;
  std::vector<cv::Point2f> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = features.keypoints[i].pt;
  Undistort(camera, pts);

  // undistorted image bounds from the corners (ORB-SLAM2 ComputeImageBounds)
  std::vector<cv::Point2f> corners = {
      {0.f, 0.f},
      {static_cast<float>(camera.width - 1), 0.f},
      {0.f, static_cast<float>(camera.height - 1)},
      {static_cast<float>(camera.width - 1), static_cast<float>(camera.height - 1)}};
  Undistort(camera, corners);
  f.min_u = std::min(corners[0].x, corners[2].x);
  f.max_u = std::max(corners[1].x, corners[3].x);
  f.min_v = std::min(corners[0].y, corners[1].y);
  f.max_v = std::max(corners[2].y, corners[3].y);

  f.uv.resize(n);
  f.depth_m.assign(n, -1.0);
  f.u_right.assign(n, -1.0);
  f.descriptors.resize(n);
  f.octave.resize(n);
  f.grid.assign(static_cast<std::size_t>(Frame::kGridRows * Frame::kGridCols), {});
  const double cell_w = (f.max_u - f.min_u) / Frame::kGridCols;
  const double cell_h = (f.max_v - f.min_v) / Frame::kGridRows;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::KeyPoint& kp = features.keypoints[i];
    f.uv[i] = Eigen::Vector2d(pts[i].x, pts[i].y);
    f.octave[i] = kp.octave;
    std::memcpy(f.descriptors[i].data(), features.descriptors.ptr(static_cast<int>(i)), 32);
    // depth is registered to the raw (distorted) colour image
    const int u = std::clamp(cvRound(kp.pt.x), 0, depth_m.cols - 1);
    const int v = std::clamp(cvRound(kp.pt.y), 0, depth_m.rows - 1);
    const float z = depth_m.at<float>(v, u);
    if (z > 0.f && std::isfinite(z)) {
      f.depth_m[i] = z;
      f.u_right[i] = f.uv[i].x() - bf / z;
    }
    const int c = static_cast<int>(std::floor((f.uv[i].x() - f.min_u) / cell_w));
    const int r = static_cast<int>(std::floor((f.uv[i].y() - f.min_v) / cell_h));
    if (c >= 0 && c < Frame::kGridCols && r >= 0 && r < Frame::kGridRows) {
      f.grid[static_cast<std::size_t>(r * Frame::kGridCols + c)].push_back(static_cast<int>(i));
    }
  }
  f.keypoints = std::move(features.keypoints);
  f.in_mask = std::move(features.in_mask);
  return f;
}

}  // namespace doaslam::vo
