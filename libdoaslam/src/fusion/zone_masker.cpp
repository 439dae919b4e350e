// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/zone_masker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"
#include "../geometry/depth_check.hpp"

namespace doaslam {

namespace {

constexpr int kFitIterations = 16;  // bisection steps of the common narrowing factor

SoundZone Scaled(const SoundZone& zone, double factor) {
  return {.center_rad = zone.center_rad,
          .low_rad = zone.center_rad - factor * (zone.center_rad - zone.low_rad),
          .high_rad = zone.center_rad + factor * (zone.high_rad - zone.center_rad)};
}

// share of the image columns covered by the union of the zones' bands
double BandFraction(const std::vector<SoundZone>& zones, const AzimuthProjector& projector,
                    const ZoneMaskOptions& options) {
  const int width = projector.Camera().width;
  std::vector<char> covered(static_cast<std::size_t>(width), 0);
  for (const auto& zone : zones) {
    if (const auto cols = ZoneColumns(zone, projector, options)) {
      std::fill(covered.begin() + cols->first, covered.begin() + cols->second + 1, 1);
    }
  }
  return static_cast<double>(std::count(covered.begin(), covered.end(), 1)) / width;
}

}  // namespace

void DepthRefineOptions::Validate() const {
  constexpr const char* kOwner = "DepthRefineOptions";
  DOASLAM_CHECK_OPTION(kOwner, depth_tolerance_m, depth_tolerance_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, depth_tolerance_ratio, depth_tolerance_ratio >= 0);
  DOASLAM_CHECK_OPTION(kOwner, far_extent_m, far_extent_m >= 0);
  DOASLAM_CHECK_OPTION(kOwner, band_scale, band_scale >= 1);
  DOASLAM_CHECK_OPTION(kOwner, floor_margin_m, floor_margin_m > 0);
  DOASLAM_CHECK_RANGE(kOwner, dilate_px, 0, 256);
}

void ZoneMaskerOptions::Validate() const {
  constexpr const char* kOwner = "ZoneMaskerOptions";
  zones.Validate();
  mask.Validate();
  surface.Validate();
  floor.Validate();
  depth.Validate();
  DOASLAM_CHECK_OPTION(kOwner, source_radius_m, source_radius_m >= 0);
  DOASLAM_CHECK_OPTION(kOwner, max_subtended_half_width_deg,
                       max_subtended_half_width_deg > 0 && max_subtended_half_width_deg <= 90);
  DOASLAM_CHECK_OPTION(kOwner, max_band_fraction, max_band_fraction > 0 && max_band_fraction <= 1);
}

ZoneMasker::ZoneMasker(const AzimuthProjector& projector, const Eigen::VectorXd& grid_azimuth_rad,
                       const ZoneMaskerOptions& options)
    : projector_(projector), grid_azimuth_rad_(grid_azimuth_rad), options_(options) {
  options_.Validate();
}

ZoneMaskResult ZoneMasker::Compute(const std::vector<const DoaFrame*>& frames, const cv::Mat& depth_m) const {
  const auto& cam = projector_.Camera();
  const bool has_depth = !depth_m.empty();
  if (has_depth) detail::RequireDepthOfCamera(depth_m, cam, "ZoneMasker");
  if (options_.depth_refined && !has_depth) throw InputError("ZoneMasker: depth refinement needs a depth image");

  // the zones of every peak of every frame, with the source surface along each centre
  ZoneMaskResult result;
  std::vector<std::optional<SourceSurface>> surfaces;
  const bool wants_surface = has_depth && (options_.source_radius_m > 0.0 || options_.depth_refined);
  // the floor of the whole image, found once for all zones
  bool floor_searched = false;
  std::optional<FloorPlane> floor;
  for (const DoaFrame* frame : frames) {
    std::vector<double> peaks;
    for (const auto& p : frame->peaks) peaks.push_back(p.azimuth_rad);
    for (const auto& zone : ZonesFromWeights(grid_azimuth_rad_, frame->weights, peaks, options_.zones)) {
      // frames of one image often repeat a peak: its surface is found once
      std::optional<SourceSurface> surface;
      const auto same = std::find_if(result.zones.begin(), result.zones.end(),
                                     [&](const SoundZone& z) { return z.center_rad == zone.center_rad; });
      if (same != result.zones.end()) {
        surface = surfaces[static_cast<std::size_t>(same - result.zones.begin())];
      } else if (wants_surface) {
        if (!floor_searched) {
          floor = EstimateFloor(depth_m, cam, options_.floor);
          floor_searched = true;
        }
        surface = FindSourceSurface(depth_m, projector_, SearchZone(zone), options_.surface,
                                    floor ? &*floor : nullptr);
      }
      result.zones.push_back(surface ? WidenToSubtend(zone, options_.source_radius_m, surface->range_m,
                                                      options_.max_subtended_half_width_deg)
                                     : zone);
      surfaces.push_back(surface);
    }
  }

  if (!options_.depth_refined) {
    FitBands(result.zones);
    result.mask = ZoneMask(result.zones, projector_, options_.mask);
    return result;
  }
  result.mask = cv::Mat(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
  // what drop_floor leaves out: level pixels near the floor, or without one, below the seed
  std::optional<LevelSurfaces> level;
  cv::Mat floor_height_m;
  const bool any_surface =
      std::any_of(surfaces.begin(), surfaces.end(), [](const auto& s) { return s.has_value(); });
  if (options_.depth.drop_floor && any_surface) {
    level = LevelSurfaces::Of(depth_m, cam);
    if (floor) floor_height_m = floor->HeightMap(depth_m, cam);
  }
  for (std::size_t i = 0; i < result.zones.size(); ++i) {
    const SoundZone& zone = result.zones[i];
    const auto done = result.zones.begin() + static_cast<long>(i);
    if (std::find(result.zones.begin(), done, zone) != done) continue;  // a repeated zone adds nothing
    if (!surfaces[i]) {
      result.mask |= ZoneMask({zone}, projector_, options_.mask);
      continue;
    }
    const SoundZone wide = Scaled(zone, options_.depth.band_scale);
    const SoundZone capped{.center_rad = wide.center_rad,
                           .low_rad = std::max(wide.low_rad, wide.center_rad - 0.5 * std::numbers::pi),
                           .high_rad = std::min(wide.high_rad, wide.center_rad + 0.5 * std::numbers::pi)};
    result.mask |= RefineWithDepth(ZoneMask({capped}, projector_, options_.mask), *surfaces[i], depth_m,
                                   level ? &*level : nullptr, floor_height_m);
  }
  return result;
}

SoundZone ZoneMasker::SearchZone(const SoundZone& zone) const {
  if (!(options_.source_radius_m > 0.0)) return zone;
  // a source as wide as it is far subtends more than the cap: the widest the zone can become
  const double max_deg = options_.max_subtended_half_width_deg;
  return WidenToSubtend(zone, std::tan(max_deg * std::numbers::pi / 180.0), 1.0, max_deg);
}

void ZoneMasker::FitBands(std::vector<SoundZone>& zones) const {
  if (options_.max_band_fraction >= 1.0 || BandFraction(zones, projector_, options_.mask) <= options_.max_band_fraction) {
    return;
  }
  // the largest common factor whose narrowed zones fit (the band fraction grows with the factor)
  double fits = 0.0, too_wide = 1.0;
  for (int it = 0; it < kFitIterations; ++it) {
    const double factor = 0.5 * (fits + too_wide);
    std::vector<SoundZone> narrowed;
    for (const auto& z : zones) narrowed.push_back(Scaled(z, factor));
    (BandFraction(narrowed, projector_, options_.mask) <= options_.max_band_fraction ? fits : too_wide) = factor;
  }
  for (auto& z : zones) z = Scaled(z, fits);
}

cv::Mat ZoneMasker::RefineWithDepth(const cv::Mat& band, const SourceSurface& surface, const cv::Mat& depth_m,
                                    const LevelSurfaces* level, const cv::Mat& floor_height_m) const {
  const auto& opt = options_.depth;
  if (!band.at<std::uint8_t>(surface.pixel)) return band;
  // everything below stays inside the band, so it is computed on the band's bounding box only
  // (a band is a range of columns): the segment, its dilation and the result are the same
  const cv::Rect box = cv::boundingRect(band);
  const cv::Point seed = surface.pixel - box.tl();
  const cv::Mat band_box = band(box), depth_box = depth_m(box);
  // the connected pixels of the band from the tolerance in front of the surface's depth to the
  // source's body behind it
  const double tol_m = std::max(opt.depth_tolerance_m, opt.depth_tolerance_ratio * surface.depth_m);
  const double far_m = std::max(tol_m, opt.far_extent_m);
  cv::Mat within = (depth_box > surface.depth_m - tol_m) & (depth_box < surface.depth_m + far_m) & band_box;
  if (level) {
    // the floor: level pixels near the floor plane, or without one, lower than the seed (camera y
    // grows downwards); a robot's top is level too, but above the floor
    const auto& cam = projector_.Camera();
    const double seed_height_m = depth_m.at<float>(surface.pixel) * (surface.pixel.y - cam.cy) / cam.fy;
    const cv::Mat near_floor = floor_height_m.empty() ? cv::Mat(level->height_m(box) > seed_height_m)
                                                      : cv::Mat(floor_height_m(box) < opt.floor_margin_m);
    within &= ~(level->level(box) & near_floor);
  }
  if (!within.at<std::uint8_t>(seed)) return band;
  cv::Mat labels;
  cv::connectedComponents(within, labels, 8, CV_32S);
  cv::Mat segment = labels == labels.at<int>(seed);
  if (opt.dilate_px > 0) {
    // the default border adds nothing to a dilation, as the pixels outside the box would not
    const int k = 2 * opt.dilate_px + 1;
    cv::dilate(segment, segment, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  }
  cv::Mat refined(band.size(), CV_8UC1, cv::Scalar(0));
  cv::Mat refined_box = refined(box);
  cv::bitwise_and(segment, band_box, refined_box);
  return refined;
}

}  // namespace doaslam
