// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// A robot-sized box on the floor in front of a wall, ray-cast to a depth image, for the tests of
// the source surface, the floor and the depth-refined zones.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/core.hpp>

#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam::test {

// Seen by a camera camera_height_m above the floor and pitched down by pitch_deg. The scene frame
// has x right, y down, z forward and horizontal, its origin at the camera; depth is the camera z
// of the nearest hit. The box has a front face, facing the camera, and a top.
struct BoxScene {
  double camera_height_m = 0.7;
  double pitch_deg = 0.0;
  double box_center_x_m = 0.0;  // lateral position of the box's front face centre
  double box_depth_m = 2.0;     // horizontal distance of the front face
  double box_half_width_m = 0.45;
  double box_height_m = 0.4;
  double box_length_m = 0.6;  // from the front face back
  double wall_depth_m = 5.0;

  static PinholeCamera Camera() {
    return {.width = 640, .height = 480, .fx = 500.0, .fy = 500.0, .cx = 319.5, .cy = 239.5};
  }

  cv::Mat Render() const {
    const PinholeCamera cam = Camera();
    cv::Mat depth(cam.height, cam.width, CV_32F);
    const double pitch_rad = pitch_deg * std::numbers::pi / 180.0;
    const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
    const double top_m = camera_height_m - box_height_m;  // scene y of the box's top
    const auto on_box = [&](double x_m, double z_m) {
      return std::abs(x_m - box_center_x_m) <= box_half_width_m && z_m >= box_depth_m &&
             z_m <= box_depth_m + box_length_m;
    };
    for (int v = 0; v < cam.height; ++v) {
      for (int u = 0; u < cam.width; ++u) {
        // camera ray with unit camera depth, rotated into the scene frame (pitch about x)
        const double x = (u - cam.cx) / cam.fx, y_c = (v - cam.cy) / cam.fy;
        const double y = c * y_c + s, z = -s * y_c + c;
        double t = std::numeric_limits<double>::infinity();
        if (y > 0) t = camera_height_m / y;  // floor
        if (z > 0) t = std::min(t, wall_depth_m / z);
        if (z > 0) {
          const double tb = box_depth_m / z;  // front face
          if (on_box(tb * x, box_depth_m) && tb * y >= top_m && tb * y <= camera_height_m) {
            t = std::min(t, tb);
          }
        }
        if (top_m > 0 && y > 0) {
          const double tt = top_m / y;  // top
          if (on_box(tt * x, tt * z)) t = std::min(t, tt);
        }
        depth.at<float>(v, u) =
            static_cast<float>(t);  // t is the camera depth: the ray has z_c = 1
      }
    }
    return depth;
  }
};

}  // namespace doaslam::test
