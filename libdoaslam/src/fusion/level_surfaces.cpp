// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/level_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "doaslam/error.hpp"
#include "../geometry/depth_check.hpp"

namespace doaslam {

namespace {

constexpr std::size_t kMinPoints = 50;  // level points needed for a plane
constexpr unsigned kSeed = 12345;        // RANSAC's random draws: the same floor every run
constexpr double kBelow_m = 0.1;         // a point this far below a plane is seen through it
constexpr int kRefits = 3;               // least-squares refits of the best sample plane
constexpr int kRows = 3;                 // a pixel is level towards the pixel this many rows below
constexpr double kStep_m = 0.15;         // ... unless their depths differ by this (an occluding edge)

// a pixel at row v with depth z is level towards the one kRows below it (depth z_below): their
// camera points differ less in height (y) than in depth, and by less than kStep_m in depth. The
// camera's cy and fy are copied in, and the test has no branch, so that a loop over a row's
// pixels is vectorised.
struct LevelTest {
  double cy = 0.0;
  double fy = 1.0;
  explicit LevelTest(const PinholeCamera& cam) : cy(cam.cy), fy(cam.fy) {}
  bool operator()(float z, float z_below, int v) const {
    const double dz = std::abs(static_cast<double>(z_below) - z);
    const double dy = std::abs((z_below * (v + kRows - cy) - z * (v - cy)) / fy);
    return (z > 0.0f) & (z_below > 0.0f) & (dy < dz) & (dz < kStep_m);
  }
};

struct PlaneFit {
  FloorPlane plane;
  std::vector<int> inliers;
};

std::vector<int> Supporters(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<int>& candidates, const FloorPlane& plane,
                            double inlier_m) {
  std::vector<int> in;
  for (int i : candidates) {
    if (std::abs(plane.HeightOf(points[static_cast<std::size_t>(i)])) < inlier_m) in.push_back(i);
  }
  return in;
}

// the plane facing up, below the camera, through three of `candidates` with the most supporters,
// refitted to them by least squares (the normal is the covariance's least eigenvector)
std::optional<PlaneFit> BestPlane(const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<int>& candidates, const FloorOptions& options,
                                  std::mt19937& rng) {
  if (candidates.size() < kMinPoints) return std::nullopt;
  const double min_up = std::cos(options.max_tilt_deg * std::numbers::pi / 180.0);
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  const auto facing_up = [&](Eigen::Vector3d n,
                             const Eigen::Vector3d& on_plane) -> std::optional<FloorPlane> {
    if (n.y() > 0) n = -n;
    const double height_m = -n.dot(on_plane);
    if (-n.y() < min_up || height_m <= 0.0) return std::nullopt;
    return FloorPlane{.up_in_cam = n, .camera_height_m = height_m};
  };
  std::optional<PlaneFit> best;
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::Vector3d& a = points[static_cast<std::size_t>(candidates[pick(rng)])];
    const Eigen::Vector3d& b = points[static_cast<std::size_t>(candidates[pick(rng)])];
    const Eigen::Vector3d& c = points[static_cast<std::size_t>(candidates[pick(rng)])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    const auto plane = facing_up(n.normalized(), a);
    if (!plane) continue;
    auto in = Supporters(points, candidates, *plane, options.inlier_m);
    if (!best || in.size() > best->inliers.size()) best = PlaneFit{*plane, std::move(in)};
  }
  if (!best) return std::nullopt;
  // least-squares refits to the supporters: a sample plane tilted by a degree supports only a wedge
  // of a floor that reaches 5 m, so the supporters are taken again after each refit
  for (int refit = 0; refit < kRefits && best->inliers.size() >= 3; ++refit) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : best->inliers) mean += points[static_cast<std::size_t>(i)];
    mean /= static_cast<double>(best->inliers.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int i : best->inliers) {
      const Eigen::Vector3d d = points[static_cast<std::size_t>(i)] - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const auto plane = facing_up(eig.eigenvectors().col(0), mean);
    if (!plane) break;
    best->plane = *plane;
    best->inliers = Supporters(points, candidates, *plane, options.inlier_m);
  }
  return best;
}

}  // namespace

LevelSurfaces LevelSurfaces::Of(const cv::Mat& depth_m, const PinholeCamera& cam) {
  detail::RequireDepthOfCamera(depth_m, cam, "LevelSurfaces::Of");
  LevelSurfaces s{.level = cv::Mat(depth_m.size(), CV_8U, cv::Scalar(0)),
                  .height_m = cv::Mat(depth_m.size(), CV_32F)};
  const LevelTest level_towards_below(cam);
  const int cols = depth_m.cols;  // a copy: the stores to `level` may alias any memory
  for (int v = 0; v < depth_m.rows; ++v) {
    s.height_m.row(v) = depth_m.row(v) * ((v - cam.cy) / cam.fy);
    if (v + kRows >= depth_m.rows) continue;
    const float* z = depth_m.ptr<float>(v);
    const float* z_below = depth_m.ptr<float>(v + kRows);
    std::uint8_t* level = s.level.ptr<std::uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      level[u] = level_towards_below(z[u], z_below[u], v) ? 255 : 0;
    }
  }
  return s;
}

cv::Mat FloorPlane::HeightMap(const cv::Mat& depth_m, const PinholeCamera& cam) const {
  detail::RequireDepthOfCamera(depth_m, cam, "FloorPlane::HeightMap");
  cv::Mat height(depth_m.size(), CV_32F);
  // copies, so that the row loop is vectorised
  const double up_x = up_in_cam.x(), cx = cam.cx, fx = cam.fx, height_m = camera_height_m;
  const int cols = depth_m.cols;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    float* h = height.ptr<float>(v);
    const double along_v = up_in_cam.y() * (v - cam.cy) / cam.fy + up_in_cam.z();
    for (int u = 0; u < cols; ++u) {
      const double per_depth = up_x * (u - cx) / fx + along_v;
      h[u] = static_cast<float>(z[u] * per_depth + height_m);
      if (!(z[u] > 0.0f)) h[u] = 0.0f;
    }
  }
  return height;
}

void FloorOptions::Validate() const {
  constexpr const char* kOwner = "FloorOptions";
  DOASLAM_CHECK_OPTION(kOwner, inlier_m, inlier_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, max_tilt_deg, max_tilt_deg > 0 && max_tilt_deg < 90);
  DOASLAM_CHECK_OPTION(kOwner, min_share, min_share > 0 && min_share <= 1);
  DOASLAM_CHECK_OPTION(kOwner, min_below_m, min_below_m >= 0);
  DOASLAM_CHECK_OPTION(kOwner, max_below_share, max_below_share >= 0 && max_below_share < 1);
  DOASLAM_CHECK_RANGE(kOwner, iterations, 1, 10000);
  DOASLAM_CHECK_RANGE(kOwner, pixel_step, 1, 1024);
}

std::optional<FloorPlane> EstimateFloor(const cv::Mat& depth_m, const PinholeCamera& cam,
                                        const FloorOptions& options) {
  options.Validate();
  detail::RequireDepthOfCamera(depth_m, cam, "EstimateFloor");
  // sampled points level towards the pixel below and from the pixel above: the foot of a wall,
  // level towards the floor below it, would tilt a floor seen only far away
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> seen;  // every sampled pixel with depth
  const LevelTest level_towards_below(cam);
  for (int v = kRows; v + kRows < depth_m.rows; v += options.pixel_step) {
    const float* z_above = depth_m.ptr<float>(v - kRows);
    const float* z = depth_m.ptr<float>(v);
    const float* z_below = depth_m.ptr<float>(v + kRows);
    for (int u = 0; u < depth_m.cols; u += options.pixel_step) {
      if (!(z[u] > 0.0f)) continue;
      seen.push_back(cam.Unproject(Eigen::Vector2d(u, v), z[u]));
      if (level_towards_below(z[u], z_below[u], v) && level_towards_below(z_above[u], z[u], v - kRows)) {
        points.push_back(seen.back());
      }
    }
  }
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  std::mt19937 rng(kSeed);
  const auto first = BestPlane(points, all, options, rng);
  if (!first) return std::nullopt;
  // the second plane among the points the first leaves (both index lists are ascending)
  std::vector<int> rest;
  std::set_difference(all.begin(), all.end(), first->inliers.begin(), first->inliers.end(),
                      std::back_inserter(rest));
  const auto second = BestPlane(points, rest, options, rng);
  const bool second_is_floor =
      second &&
      static_cast<double>(second->inliers.size()) >=
          options.min_share * static_cast<double>(first->inliers.size()) &&
      second->plane.camera_height_m >= first->plane.camera_height_m + options.min_below_m;
  const FloorPlane& floor = second_is_floor ? second->plane : first->plane;
  const auto below = std::count_if(seen.begin(), seen.end(), [&](const Eigen::Vector3d& p) {
    return floor.HeightOf(p) <= -kBelow_m;
  });
  if (static_cast<double>(below) > options.max_below_share * static_cast<double>(seen.size())) {
    return std::nullopt;
  }
  return floor;
}

}  // namespace doaslam
