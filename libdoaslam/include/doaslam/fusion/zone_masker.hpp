// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "doaslam/doa/doa_localizer.hpp"
#include "doaslam/fusion/level_surfaces.hpp"
#include "doaslam/fusion/sound_zone.hpp"
#include "doaslam/fusion/source_surface.hpp"

namespace doaslam {

struct DepthRefineOptions {
  double depth_tolerance_m = 0.25;      // a segment keeps pixels within this of the surface depth
  double depth_tolerance_ratio = 0.08;  // ... or within this share of it, whichever is larger
  double far_extent_m = 0.7;  // ... and up to this far behind it (the source's body: tops, sides)
  double band_scale = 2.0;    // the zone is widened by this factor about its centre before the
                              // cut (at most 90 deg each side): the segment, not the band, bounds it
  bool drop_floor = true;     // leave out the floor the source stands on, so that the segment
                              // does not run along it: level pixels within floor_margin_m of the
                              // floor plane, or, when none is found, lower than the seed
  double floor_margin_m = 0.05;
  int dilate_px = 6;          // the segment is widened by this many pixels
  void Validate() const;
};

struct ZoneMaskerOptions {
  SoundZoneOptions zones;       // adaptive growth or fixed width
  ZoneMaskOptions mask;         // column bands
  double source_radius_m = 0.35;  // half-width of a sounding robot for range-aware zones (0: off)
  double max_subtended_half_width_deg = 45.0;  // cap of the range-aware widening, each side
  SourceSurfaceOptions surface; // finding the source's range in the depth image
  FloorOptions floor;           // the floor plane, for the source surface and drop_floor
  double max_band_fraction = 0.75;  // full-height bands cover at most this share of the columns (1: no cap)
  bool depth_refined = false;   // cut each band to the depth segment of the source
  DepthRefineOptions depth;     // used when depth_refined
  void Validate() const;
};

/// The zones of one image and the exclusion mask they give (CV_8U, 255 = excluded).
struct ZoneMaskResult {
  std::vector<SoundZone> zones;
  cv::Mat mask;
};

/// Turns the DOA frames belonging to one image into its exclusion mask: the union of the
/// sound-zone bands of every peak of every frame.
/// - Range-aware zones (source_radius_m > 0, depth given): the source's range is the distance to
///   the nearest upright surface, or surface above the floor (EstimateFloor), along its direction
///   (FindSourceSurface, searched up to max_subtended_half_width_deg from the direction, so also
///   at the image border for a source heard just outside the view), and the zone is widened to
///   the angle a source of half-width source_radius_m subtends there (WidenToSubtend), so a robot
///   near the camera is covered across its whole width.
/// - Full-height bands (no depth refinement) never cover more than max_band_fraction of the
///   columns: beyond it every zone is narrowed about its centre by a common factor, so the
///   odometry keeps static background to track.
/// - With depth refinement each band keeps only the connected depth segment of the source's
///   surface, so the background behind and beside a robot keeps its features.
class ZoneMasker {
 public:
  ZoneMasker(const AzimuthProjector& projector, const Eigen::VectorXd& grid_azimuth_rad,
             const ZoneMaskerOptions& options);

  /// `depth_m` (CV_32F metres, 0 = none) may be empty without depth refinement: the zones then
  /// keep their angular width. Throws InputError for depth of another type or size. The mask is
  /// all zero when no frame has a peak.
  ZoneMaskResult Compute(const std::vector<const DoaFrame*>& frames, const cv::Mat& depth_m) const;

 private:
  // with `level` (drop_floor), its level pixels lower than floor_margin_m in `floor_height_m`,
  // or, when that is empty, lower than the seed, are left out of the segment
  cv::Mat RefineWithDepth(const cv::Mat& band, const SourceSurface& surface, const cv::Mat& depth_m,
                          const LevelSurfaces* level, const cv::Mat& floor_height_m) const;
  void FitBands(std::vector<SoundZone>& zones) const;
  // where the source's surface is looked for: with range-aware zones, the zone widened to
  // max_subtended_half_width_deg, so that a source heard just outside the field of view, whose
  // near side may already be in the image, is looked for at the image border
  SoundZone SearchZone(const SoundZone& zone) const;

  AzimuthProjector projector_;
  Eigen::VectorXd grid_azimuth_rad_;
  ZoneMaskerOptions options_;
};

}  // namespace doaslam
