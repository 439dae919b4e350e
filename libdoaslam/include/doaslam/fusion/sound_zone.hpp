// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Sound-source confidence zones: angular intervals around each peak of the DOA weight map, and the
// image mask they cover (the fusion step of audio-masked RGB-D odometry).
#pragma once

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
};

struct SoundZoneOptions {
  bool adaptive = true;             // grow along the weight map (doaslam); false: fixed width (vo+doa)
  double keep_fraction = 0.2;       // grow while weight >= keep_fraction * peak weight
  double max_half_width_deg = 30.0; // cap on each side
  double min_half_width_deg = 10.0; // never narrower than this on each side (and the fixed width)
  void Validate() const;
};

/// For each peak azimuth, extends over neighbouring candidates left and right while the weight
/// stays above keep_fraction of the peak and keeps decreasing (a valley or the cap stops it), then
/// widens to at least min_half_width_deg. `azimuth_rad` is the circular candidate grid (uniform
/// spacing), `weights` its weight map.
std::vector<SoundZone> ZonesFromWeights(const Eigen::VectorXd& azimuth_rad,
                                        const Eigen::VectorXf& weights,
                                        const std::vector<double>& peak_azimuths_rad,
                                        const SoundZoneOptions& options);

struct ZoneMaskOptions {
  double sample_step_deg = 0.5;  // the zone's edge rays are sampled this finely
  int dilate_px = 0;             // widen each band by this many columns on each side
  void Validate() const;
};

/// The mask (CV_8U, 255 = excluded) is the union over zones of the bands of columns their rays
/// project to (far field), over the full image height. Parts of a zone behind the camera are
/// ignored; a zone reaching past the field of view runs to the image border.
cv::Mat ZoneMask(const std::vector<SoundZone>& zones, const AzimuthProjector& projector,
                 const ZoneMaskOptions& options = {});

}  // namespace doaslam
