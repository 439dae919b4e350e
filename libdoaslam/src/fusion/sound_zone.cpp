// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/sound_zone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "doaslam/doa/candidate_grid.hpp"
#include "doaslam/error.hpp"

namespace doaslam {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// number of grid steps the zone grows from `peak` in direction `step` (+1 or -1)
int GrowSteps(const Eigen::VectorXf& w, int peak, int step, int max_steps, double keep_fraction) {
  // a peak without weight (a doa.txt may say 0) has nothing to grow along
  if (!(w(peak) > 0.0f)) return 0;
  const int n = static_cast<int>(w.size());
  const float floor = static_cast<float>(keep_fraction) * w(peak);
  int steps = 0;
  float previous = w(peak);
  while (steps < max_steps) {
    const float next = w(((peak + step * (steps + 1)) % n + n) % n);
    if (next < floor || next > previous) break;  // below the fraction, or past a valley
    previous = next;
    ++steps;
  }
  return steps;
}

}  // namespace

void SoundZoneOptions::Validate() const {
  constexpr const char* kOwner = "SoundZoneOptions";
  DOASLAM_CHECK_OPTION(kOwner, keep_fraction, keep_fraction > 0 && keep_fraction <= 1);
  DOASLAM_CHECK_RANGE(kOwner, min_half_width_deg, 0, 90);
  DOASLAM_CHECK_RANGE(kOwner, max_half_width_deg, min_half_width_deg, 90);
}

void ZoneMaskOptions::Validate() const {
  DOASLAM_CHECK_RANGE("ZoneMaskOptions", sample_step_deg, 0.01, 5);
  // at most the widest image PinholeCamera takes
  DOASLAM_CHECK_RANGE("ZoneMaskOptions", dilate_px, 0, 16384);
}

std::vector<SoundZone> ZonesFromWeights(const Eigen::VectorXd& azimuth_rad,
                                        const Eigen::VectorXf& weights,
                                        const std::vector<double>& peak_azimuths_rad,
                                        const SoundZoneOptions& options) {
  options.Validate();
  if (azimuth_rad.size() < 2 || weights.size() != azimuth_rad.size()) {
    throw InputError("ZonesFromWeights: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(azimuth_rad.size()) + " candidate azimuths");
  }
  const double step_rad = 2.0 * std::numbers::pi / static_cast<double>(azimuth_rad.size());
  const int max_steps = static_cast<int>(std::floor(options.max_half_width_deg * kDegToRad / step_rad + 1e-9));
  const double min_half_rad = options.min_half_width_deg * kDegToRad;
  std::vector<SoundZone> zones;
  for (double peak_az : peak_azimuths_rad) {
    SoundZone zone{.center_rad = peak_az, .low_rad = peak_az - min_half_rad, .high_rad = peak_az + min_half_rad};
    if (options.adaptive) {
      const int peak = NearestAzimuthIndex(azimuth_rad, peak_az);
      const double up = GrowSteps(weights, peak, +1, max_steps, options.keep_fraction) * step_rad;
      const double down = GrowSteps(weights, peak, -1, max_steps, options.keep_fraction) * step_rad;
      zone.high_rad = peak_az + std::max(up, min_half_rad);
      zone.low_rad = peak_az - std::max(down, min_half_rad);
    }
    zones.push_back(zone);
  }
  return zones;
}

SoundZone WidenToSubtend(const SoundZone& zone, double source_radius_m, double range_m,
                         double max_half_width_deg) {
  if (!(source_radius_m > 0.0) || !(range_m > 0.0)) return zone;
  const double half_rad = std::min(std::atan(source_radius_m / range_m), max_half_width_deg * kDegToRad);
  return {.center_rad = zone.center_rad,
          .low_rad = std::min(zone.low_rad, zone.center_rad - half_rad),
          .high_rad = std::max(zone.high_rad, zone.center_rad + half_rad)};
}

std::optional<std::pair<int, int>> ZoneColumns(const SoundZone& zone, const AzimuthProjector& projector,
                                               const ZoneMaskOptions& options) {
  options.Validate();
  const int width = projector.Camera().width;
  const double step_rad = options.sample_step_deg * kDegToRad;
  // sample the zone's rays; keep the extreme columns of those in front of the camera
  double lo = 1e300, hi = -1e300;
  const int samples = static_cast<int>(std::ceil((zone.high_rad - zone.low_rad) / step_rad));
  for (int k = 0; k <= samples; ++k) {
    const double az = std::min(zone.low_rad + k * step_rad, zone.high_rad);
    if (const auto u = projector.FarFieldColumn(az)) {
      lo = std::min(lo, *u);
      hi = std::max(hi, *u);
    }
  }
  if (lo > hi) return std::nullopt;  // entirely behind the camera
  // a ray grazing the image plane projects to ~fx * 1e6 px: clamp before the cast to int, far
  // enough out that the band is the same
  const double reach = width + options.dilate_px + 1.0;
  lo = std::clamp(lo, -reach, 2.0 * reach);
  hi = std::clamp(hi, -reach, 2.0 * reach);
  const int first = std::max(0, static_cast<int>(std::floor(lo)) - options.dilate_px);
  const int last = std::min(width - 1, static_cast<int>(std::ceil(hi)) + options.dilate_px);
  if (first > last) return std::nullopt;  // entirely outside the field of view
  return std::make_pair(first, last);
}

cv::Mat ZoneMask(const std::vector<SoundZone>& zones, const AzimuthProjector& projector,
                 const ZoneMaskOptions& options) {
  options.Validate();
  const auto& cam = projector.Camera();
  cv::Mat mask(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
  for (const auto& zone : zones) {
    if (const auto cols = ZoneColumns(zone, projector, options)) mask.colRange(cols->first, cols->second + 1).setTo(255);
  }
  return mask;
}

}  // namespace doaslam
