// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Sound-source confidence zones: angular intervals around each peak of the DOA weight map, and the
// image mask they cover (the fusion step of audio-masked RGB-D odometry).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "doaslam/fusion/azimuth_projection.hpp"

namespace doaslam {

/// An azimuth interval [low, high] (low <= high, may extend beyond ±pi across the wrap).
struct SoundZone {
  double center_rad = 0.0;
  double low_rad = 0.0;
  double high_rad = 0.0;
  bool operator==(const SoundZone&) const = default;
};

struct SoundZoneOptions {
  bool adaptive = true;             // grow along the weight map (doaslam); false: fixed width (vo+doa)
  double keep_fraction = 0.2;       // grow while weight >= keep_fraction * peak weight
  double max_half_width_deg = 30.0; // cap on each side
  double min_half_width_deg = 10.0; // never narrower than this on each side (and the fixed width)
  void Validate() const;
};

/// For each peak azimuth, extends over neighbouring candidates left and right while the weight is
/// at least keep_fraction of the peak and not larger than the previous one (a rise after a valley,
/// or the cap, stops it), then widens to at least min_half_width_deg. `azimuth_rad` is the
/// circular candidate grid (uniform spacing), `weights` its weight map.
std::vector<SoundZone> ZonesFromWeights(const Eigen::VectorXd& azimuth_rad,
                                        const Eigen::VectorXf& weights,
                                        const std::vector<double>& peak_azimuths_rad,
                                        const SoundZoneOptions& options);

/// Widens `zone` so that it covers a source of half-width `source_radius_m` whose nearest surface
/// lies `range_m` from the array: a face of half-width w seen square-on at distance rho spans the
/// directions within atan(w / rho) of its centre (pinhole geometry, ALGORITHMS.md §5.2), so each
/// side of the zone reaches at least that far from the zone's centre, but no farther than
/// max_half_width_deg. A side already wider is kept.
SoundZone WidenToSubtend(const SoundZone& zone, double source_radius_m, double range_m,
                         double max_half_width_deg);

struct ZoneMaskOptions {
  double sample_step_deg = 0.5;  // the zone's edge rays are sampled this finely
  int dilate_px = 0;             // widen each band by this many columns on each side
  void Validate() const;
};

/// Columns [first, last] of the band a zone's rays project to (far field), clipped to the image;
/// nullopt when the zone is behind the camera or outside the field of view.
std::optional<std::pair<int, int>> ZoneColumns(const SoundZone& zone, const AzimuthProjector& projector,
                                               const ZoneMaskOptions& options = {});

/// The mask (CV_8U, 255 = excluded) is the union over zones of the bands of columns their rays
/// project to (far field), over the full image height. Parts of a zone behind the camera are
/// ignored; a zone reaching past the field of view runs to the image border.
cv::Mat ZoneMask(const std::vector<SoundZone>& zones, const AzimuthProjector& projector,
                 const ZoneMaskOptions& options = {});

}  // namespace doaslam
