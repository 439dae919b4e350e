// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/source_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "doaslam/error.hpp"
#include "../geometry/depth_check.hpp"

namespace doaslam {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Candidate {
  float depth_m;
  cv::Point pixel;
};

// the zone's columns within half_width_px of its centre's column (moved to the nearest border of
// the zone's band when the centre is outside it), or nullopt when the zone is not in the image
std::optional<std::pair<int, int>> StripColumns(const AzimuthProjector& projector, const SoundZone& zone,
                                                double half_width_px) {
  const auto band = ZoneColumns(zone, projector);
  if (!band) return std::nullopt;
  const auto center = projector.FarFieldColumn(zone.center_rad);
  // behind the camera the centre is taken on the side of the band it lies towards: the border
  // its direction points to (camera x to the right), whatever the array's mounting
  const bool to_the_right = (projector.CamFromArray().linear() * DirectionInArray(zone.center_rad)).x() > 0.0;
  const double u = center ? *center : (to_the_right ? band->second : band->first);
  const double u_in_band = std::clamp(u, static_cast<double>(band->first), static_cast<double>(band->second));
  const int first = std::max(band->first, static_cast<int>(std::floor(u_in_band - half_width_px)));
  const int last = std::min(band->second, static_cast<int>(std::ceil(u_in_band + half_width_px)));
  return std::make_pair(first, last);
}

}  // namespace

void SourceSurfaceOptions::Validate() const {
  constexpr const char* kOwner = "SourceSurfaceOptions";
  DOASLAM_CHECK_OPTION(kOwner, strip_half_width_deg, strip_half_width_deg > 0 && strip_half_width_deg <= 45);
  DOASLAM_CHECK_OPTION(kOwner, upright_baseline_m, upright_baseline_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, upright_ratio, upright_ratio > 0);
  DOASLAM_CHECK_OPTION(kOwner, min_above_floor_m, min_above_floor_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, min_surface_px, min_surface_px >= 1);
  DOASLAM_CHECK_RANGE(kOwner, pixel_step, 1, 1024);
}

std::optional<SourceSurface> FindSourceSurface(const cv::Mat& depth_m, const AzimuthProjector& projector,
                                               const SoundZone& zone, const SourceSurfaceOptions& options,
                                               const FloorPlane* floor) {
  options.Validate();
  const auto& cam = projector.Camera();
  detail::RequireDepthOfCamera(depth_m, cam, "FindSourceSurface");
  const auto strip = StripColumns(projector, zone, cam.fx * std::tan(options.strip_half_width_deg * kDegToRad));
  if (!strip) return std::nullopt;

  // candidate pixels of the strip: upright — camera points P(v) = z ((u - cx)/fx, (v - cy)/fy, 1)
  // and the one k rows below differ more in height than in depth, k chosen so that they are
  // upright_baseline_m apart on a vertical surface — or above the floor
  std::vector<Candidate> candidates;
  const int step = options.pixel_step;
  for (int v = 0; v < depth_m.rows; v += step) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = strip->first; u <= strip->second; u += step) {
      const float z1 = row[u];
      if (!(z1 > 0.0f)) continue;
      if (floor && floor->HeightOf(cam.Unproject(Eigen::Vector2d(u, v), z1)) >= options.min_above_floor_m) {
        candidates.push_back({z1, {u, v}});
        continue;
      }
      const int k = std::max(1, static_cast<int>(std::lround(options.upright_baseline_m * cam.fy / z1)));
      if (v + k >= depth_m.rows) continue;
      const float z2 = depth_m.at<float>(v + k, u);
      if (!(z2 > 0.0f)) continue;
      const double dy = (z2 * (v + k - cam.cy) - z1 * (v - cam.cy)) / cam.fy;
      const double dz = static_cast<double>(z2) - z1;
      if (std::abs(dy) >= options.upright_ratio * std::abs(dz)) candidates.push_back({z1, {u, v}});
    }
  }
  const auto n = static_cast<std::size_t>(options.min_surface_px);
  if (candidates.size() < n) return std::nullopt;

  // the min_surface_px-th nearest candidate: isolated specks nearer than the surface are skipped
  std::nth_element(candidates.begin(), candidates.begin() + static_cast<long>(n - 1), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.depth_m < b.depth_m; });
  const Candidate& c = candidates[n - 1];
  const Eigen::Vector3d p_in_cam = cam.Unproject(Eigen::Vector2d(c.pixel.x, c.pixel.y), c.depth_m);
  const Eigen::Vector3d p_in_array = projector.CamFromArray().inverse() * p_in_cam;
  return SourceSurface{.depth_m = c.depth_m, .range_m = std::hypot(p_in_array.x(), p_in_array.y()), .pixel = c.pixel};
}

}  // namespace doaslam
