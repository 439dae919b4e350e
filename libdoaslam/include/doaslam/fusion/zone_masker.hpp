// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "doaslam/doa/doa_localizer.hpp"
#include "doaslam/fusion/sound_zone.hpp"

namespace doaslam {

struct DepthRefineOptions {
  double seed_columns_px = 5.0;     // seeds come from this many columns around the zone's centre
  double seed_rows_ratio = 0.2;     // ... and rows within this share of the height of the horizon
  double depth_tolerance_m = 0.25;  // a segment keeps pixels within this of the seed depth
  double depth_tolerance_ratio = 0.08;  // ... or within this share of it, whichever is larger
  int dilate_px = 6;                // the segment is widened by this many pixels
  void Validate() const;
};

struct ZoneMaskerOptions {
  SoundZoneOptions zones;       // adaptive growth or fixed width
  ZoneMaskOptions mask;         // column bands
  bool depth_refined = false;   // cut each band to the depth segment of the source
  DepthRefineOptions depth;     // used when depth_refined
  void Validate() const;
};

/// Turns the DOA frames belonging to one image into its exclusion mask (CV_8U, 255 = excluded):
/// the union of the sound-zone bands of every peak of every frame; with depth refinement each band
/// keeps only the depth segment nearest along the sound direction, so the background keeps its
/// features.
class ZoneMasker {
 public:
  ZoneMasker(const AzimuthProjector& projector, const Eigen::VectorXd& grid_azimuth_rad,
             const ZoneMaskerOptions& options);

  /// `depth_m` (CV_32F) is needed only with depth refinement. Returns an all-zero mask when no
  /// frame has a peak.
  cv::Mat Mask(const std::vector<const DoaFrame*>& frames, const cv::Mat& depth_m) const;

  /// The zones of the last Mask() call's frames, for drawing.
  std::vector<SoundZone> Zones(const std::vector<const DoaFrame*>& frames) const;

 private:
  cv::Mat RefineWithDepth(const cv::Mat& band, const SoundZone& zone, const cv::Mat& depth_m) const;

  AzimuthProjector projector_;
  Eigen::VectorXd grid_azimuth_rad_;
  ZoneMaskerOptions options_;
};

}  // namespace doaslam
