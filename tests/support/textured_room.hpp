// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// A synthetic RGB-D scene for VO tests: the inside of a box room whose walls carry a procedural
// rectangle-pattern texture, ray-cast with exact depth for a pinhole camera without distortion.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "doaslam/geometry/pinhole_camera.hpp"

namespace doaslam::test {

struct RgbdImage {
  cv::Mat gray;     // CV_8UC1
  cv::Mat depth_m;  // CV_32F, metres along the optical axis
};

class TexturedRoom {
 public:
  // small enough that side walls, floor and ceiling stay in view: well-conditioned 3-D structure
  Eigen::Vector3d min_corner{-1.2, -0.9, -1.0};
  Eigen::Vector3d max_corner{1.2, 0.9, 2.5};

  RgbdImage Render(const PinholeCamera& cam, const Eigen::Isometry3d& world_from_cam) const {
    RgbdImage out{cv::Mat(cam.height, cam.width, CV_8UC1), cv::Mat(cam.height, cam.width, CV_32F)};
    const Eigen::Matrix3d R = world_from_cam.linear();
    const Eigen::Vector3d o = world_from_cam.translation();
    for (int v = 0; v < cam.height; ++v) {
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3d d_cam((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
        const Eigen::Vector3d d = R * d_cam;
        // exit point of the ray through the box: the nearest wall along its direction
        double t = 1e9;
        int axis = 0;
        int wall = 0;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-12) continue;
          const double bound = d[a] > 0 ? max_corner[a] : min_corner[a];
          const double ta = (bound - o[a]) / d[a];
          if (ta > 0 && ta < t) {
            t = ta;
            axis = a;
            wall = 2 * a + (d[a] > 0 ? 1 : 0);
          }
        }
        const Eigen::Vector3d p = o + t * d;
        const double s = p[(axis + 1) % 3];
        const double r = p[(axis + 2) % 3];
        // every wall has its own texture
        const double value = Texture(s, r, wall);
        out.gray.at<std::uint8_t>(v, u) =
            static_cast<std::uint8_t>(std::clamp(value * 255.0, 0.0, 255.0));
        out.depth_m.at<float>(v, u) = static_cast<float>(t);  // d_cam.z == 1, so t is z
      }
    }
    return out;
  }

 private:
  static double Hash(long i, long j, int layer) {
    std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                      static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
                      static_cast<std::uint64_t>(layer) * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    return static_cast<double>(h & 0xFFFF) / 65535.0;
  }

  // Mondrian-like pattern: 8 cm cells, each split at a random point into four rectangles of
  // random grey; the rectangle corners are physical points (no aperture problem on curved edges)
  static double Texture(double x, double y, int wall) {
    constexpr double kCell = 0.08;
    const double gx = x / kCell;
    const double gy = y / kCell;
    const long i = static_cast<long>(std::floor(gx));
    const long j = static_cast<long>(std::floor(gy));
    const double sx = 0.2 + 0.6 * Hash(i, j, wall * 8);
    const double sy = 0.2 + 0.6 * Hash(i, j, wall * 8 + 1);
    const int quadrant =
        (gx - static_cast<double>(i) > sx ? 1 : 0) + (gy - static_cast<double>(j) > sy ? 2 : 0);
    return 0.1 + 0.8 * Hash(i, j, wall * 8 + 2 + quadrant);
  }
};

/// A smooth camera path through the room, looking roughly along +z: `k` frames at 30 Hz.
inline Eigen::Isometry3d SyntheticPath(int k) {
  const double t = k / 30.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3 * std::sin(0.8 * t), 0.15 * std::sin(1.3 * t), 0.2 * t);
  T.linear() = (Eigen::AngleAxisd(0.15 * std::sin(0.7 * t), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.08 * std::sin(1.1 * t), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace doaslam::test
