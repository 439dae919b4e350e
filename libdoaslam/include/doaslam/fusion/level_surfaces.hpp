// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Level surfaces of a depth image and the floor among them: what a sound zone must not take for
// its source (the floor a robot stands on) and what it may (a robot's top).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam {

/// Level pixels of a depth image (within 45 deg of horizontal towards the pixel 3 rows below,
/// without an occluding edge between them) and every pixel's camera y, for leaving out the floor.
struct LevelSurfaces {
  cv::Mat level;     // CV_8U, 255 where level
  cv::Mat height_m;  // CV_32F, camera y = z (v - cy) / fy (down)
  static LevelSurfaces Of(const cv::Mat& depth_m, const PinholeCamera& cam);
};

/// A plane in the camera frame: the height of a point above it is up_in_cam . p + camera_height_m.
struct FloorPlane {
  Eigen::Vector3d up_in_cam = -Eigen::Vector3d::UnitY();  // unit normal, towards the camera
  double camera_height_m = 0.0;                           // the camera's height above the plane
  double HeightOf(const Eigen::Vector3d& p_in_cam) const {
    return up_in_cam.dot(p_in_cam) + camera_height_m;
  }
  /// CV_32F height above the plane of every pixel's point; 0 where there is no depth.
  cv::Mat HeightMap(const cv::Mat& depth_m, const PinholeCamera& cam) const;
};

struct FloorOptions {
  double inlier_m = 0.03;      // a level point within this of a plane supports it
  double max_tilt_deg = 30.0;  // the floor's normal is within this of the camera's up (-y)
  // a second plane is the floor instead of the first with min_share of its support, lying at
  // least min_below_m below it
  double min_share = 0.1;
  double min_below_m = 0.1;
  // no floor when more than this share of the sampled pixels lies 0.1 m or more below it
  double max_below_share = 0.02;
  int iterations = 64;  // RANSAC samples per plane
  int pixel_step = 6;   // every pixel_step-th row and column of the level pixels is used
  void Validate() const;
};

/// The floor among the level pixels (as LevelSurfaces, sampled every pixel_step rows and columns,
/// level from the pixel above as well): RANSAC plane fits (Fischler & Bolles 1981, 3-point samples,
/// a fixed seed, so the result is reproducible) of the two best-supported planes facing up; the
/// floor is the lower one when it has min_share of the first's support and lies min_below_m
/// below it (a robot's top seen from above can fill more of the image than the floor it stands
/// on), else the first. Nothing is seen through a floor: nullopt when more than max_below_share
/// of the sampled pixels with depth lie 0.1 m or more below the chosen plane, with fewer than 50
/// level points, or without a plane facing up.
std::optional<FloorPlane> EstimateFloor(const cv::Mat& depth_m, const PinholeCamera& cam,
                                        const FloorOptions& options = {});

}  // namespace doaslam
