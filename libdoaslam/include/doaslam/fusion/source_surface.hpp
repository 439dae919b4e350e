// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Where a sound zone meets the scene: the nearest upright surface, or surface above the floor,
// seen along its direction in the depth image, which gives the range of the source (its distance
// is otherwise unknown).
#pragma once

#include <optional>

#include <opencv2/core.hpp>

#include "doaslam/fusion/azimuth_projection.hpp"
#include "doaslam/fusion/level_surfaces.hpp"
#include "doaslam/fusion/sound_zone.hpp"

namespace doaslam {

struct SourceSurfaceOptions {
  double strip_half_width_deg = 4.0;  // search the zone's columns within this angle of its centre
  double upright_baseline_m = 0.05;   // pixels compared this far apart vertically (at their depth)
  double upright_ratio = 1.0;         // upright where |dY| >= upright_ratio |dZ| (45 deg: 1)
  double min_above_floor_m = 0.1;     // with a floor, points this far above it are candidates too
  int min_surface_px = 60;            // the surface is the nearest with at least this many pixels
  int pixel_step = 2;                 // every pixel_step-th row and column of the strip is examined
  void Validate() const;
};

/// The nearest upright surface, or surface above the floor, along a sound direction.
struct SourceSurface {
  double depth_m = 0.0;   // camera depth of the surface
  double range_m = 0.0;   // horizontal distance from the array centre (array x-y plane)
  cv::Point pixel;        // a pixel of the surface (seed for depth segmentation)
};

/// Looks for the source of `zone` in `depth_m` (CV_32F, 0 = no data). The search strip is the
/// zone's columns within strip_half_width_deg (as columns at the image centre, fx tan) of the
/// centre's column; when the centre lies outside the image, as for a robot entering the view, the
/// strip is the part of the zone's band next to the nearest image border. A pixel of the strip is
/// a candidate when it is *upright* — its camera point and the one upright_baseline_m below it
/// differ more in camera y than in depth (|dY| >= upright_ratio |dZ|) — or, given the `floor`,
/// when its point lies min_above_floor_m or more above it. A robot's front, a person or a wall is
/// upright, and a robot's top seen from above lies above the floor; the floor in front of the
/// camera, which is nearer than a robot standing on it, is neither. The surface is the
/// min_surface_px-th nearest candidate. Returns nullopt when the zone is not in the image, or
/// fewer than min_surface_px candidates have depth. Throws InputError for depth of another type or
/// size than the camera's.
std::optional<SourceSurface> FindSourceSurface(const cv::Mat& depth_m, const AzimuthProjector& projector,
                                               const SoundZone& zone, const SourceSurfaceOptions& options = {},
                                               const FloorPlane* floor = nullptr);

}  // namespace doaslam
