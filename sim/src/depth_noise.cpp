// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/depth_noise.hpp"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"

namespace doaslam::sim {

void DepthNoiseOptions::Validate() const {
  // a structured-light sensor's range of values (defaults: Kinect v1, ALGORITHMS.md §7.8)
  DOASLAM_CHECK_RANGE("DepthNoiseOptions", shift_std_px, 0.0, 10);
  DOASLAM_CHECK_RANGE("DepthNoiseOptions", focal_px, 1.0, 1e6);
  DOASLAM_CHECK_RANGE("DepthNoiseOptions", baseline_m, 1e-3, 10);
  DOASLAM_CHECK_RANGE("DepthNoiseOptions", subpixel, 1.0, 1024);
  DOASLAM_CHECK_RANGE("DepthNoiseOptions", inverse_depth_std, 0.0, 100);
  DOASLAM_CHECK_OPTION("DepthNoiseOptions", min_depth_m, min_depth_m >= 0.0);
  DOASLAM_CHECK_OPTION("DepthNoiseOptions", max_depth_m, max_depth_m > min_depth_m);
}

cv::Mat AddDepthNoise(const cv::Mat& depth_m, const DepthNoiseOptions& o) {
  o.Validate();
  if (depth_m.type() != CV_32FC1) throw InputError("AddDepthNoise: expected a CV_32FC1 image");
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<float> shift(0.0f, static_cast<float>(o.shift_std_px));
  std::normal_distribution<double> normal(0.0, 1.0);
  // Gaussian pixel shifts; bilinear, except next to holes where the nearest value is kept
  cv::Mat map_x(depth_m.size(), CV_32FC1), map_y(depth_m.size(), CV_32FC1);
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      map_x.at<float>(v, u) = static_cast<float>(u) + shift(rng);
      map_y.at<float>(v, u) = static_cast<float>(v) + shift(rng);
    }
  }
  cv::Mat linear, nearest;
  cv::remap(depth_m, linear, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::remap(depth_m, nearest, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  cv::Mat holes = depth_m == 0.0f, near_hole;
  cv::dilate(holes, near_hole, cv::Mat());
  cv::Mat near_hole_shifted;
  cv::remap(near_hole, near_hole_shifted, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  nearest.copyTo(linear, near_hole_shifted);
  // disparity quantisation and noise on the inverted depth (simkinect's 35130 / depth_cm)
  const double fb = o.focal_px * o.baseline_m;
  cv::Mat out(depth_m.size(), CV_32FC1);
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      const double z = linear.at<float>(v, u);
      const double n = normal(rng);
      if (!(z >= o.min_depth_m && z <= o.max_depth_m)) {
        out.at<float>(v, u) = 0.0f;
        continue;
      }
      const double z_q = fb / (std::round(fb / z * o.subpixel) / o.subpixel);
      const double inverse =
          std::round(35130.0 / std::round(z_q * 100.0) + n * o.inverse_depth_std + 0.5);
      const double noisy = inverse > 0.0 ? 35130.0 / inverse / 100.0 : 0.0;
      out.at<float>(v, u) =
          noisy >= o.min_depth_m && noisy <= o.max_depth_m ? static_cast<float>(noisy) : 0.0f;
    }
  }
  return out;
}

}  // namespace doaslam::sim
