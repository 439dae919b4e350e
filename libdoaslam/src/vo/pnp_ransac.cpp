// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// PnP RANSAC with an SQPnP refit (ALGORITHMS.md §6.3).
#include "doaslam/vo/pnp_ransac.hpp"

#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "doaslam/error.hpp"

namespace doaslam::vo {

std::optional<PnpRansacResult> SolvePnpRansac(const std::vector<Eigen::Vector3d>& p_in_world,
                                              const std::vector<Eigen::Vector2d>& uv,
                                              const PinholeCamera& camera, double reprojection_px,
                                              int iterations, int min_inliers) {
  if (p_in_world.size() != uv.size()) {
    throw InputError("SolvePnpRansac: " + std::to_string(p_in_world.size()) + " points but " +
                     std::to_string(uv.size()) + " pixels");
  }
  const int n = static_cast<int>(p_in_world.size());
  if (n < 5) return std::nullopt;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    object.emplace_back(p_in_world[k].x(), p_in_world[k].y(), p_in_world[k].z());
    image.emplace_back(uv[k].x(), uv[k].y());
  }
  const cv::Mat K =
      (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec;
  cv::Mat tvec;
  std::vector<int> consensus;
  const bool solved =
      cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, iterations,
                         static_cast<float>(reprojection_px), 0.99, consensus, cv::SOLVEPNP_SQPNP);
  if (!solved) return std::nullopt;
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d R_e;
  Eigen::Vector3d t_e;
  cv::cv2eigen(R, R_e);
  cv::cv2eigen(tvec, t_e);
  PnpRansacResult result;
  result.cam_from_world.linear() = R_e;
  result.cam_from_world.translation() = t_e;
  for (int i : consensus) {
    if ((result.cam_from_world * p_in_world[static_cast<std::size_t>(i)]).z() > 0.0) {
      result.inliers.push_back(i);
    }
  }
  if (static_cast<int>(result.inliers.size()) < min_inliers) return std::nullopt;
  return result;
}

}  // namespace doaslam::vo
