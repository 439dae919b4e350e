// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/zone_masker.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"

namespace doaslam {

void DepthRefineOptions::Validate() const {
  constexpr const char* kOwner = "DepthRefineOptions";
  DOASLAM_CHECK_OPTION(kOwner, seed_columns_px, seed_columns_px >= 1);
  DOASLAM_CHECK_OPTION(kOwner, seed_rows_ratio, seed_rows_ratio > 0 && seed_rows_ratio <= 1);
  DOASLAM_CHECK_OPTION(kOwner, depth_tolerance_m, depth_tolerance_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, depth_tolerance_ratio, depth_tolerance_ratio >= 0);
  DOASLAM_CHECK_OPTION(kOwner, dilate_px, dilate_px >= 0);
}

void ZoneMaskerOptions::Validate() const {
  zones.Validate();
  mask.Validate();
  depth.Validate();
}

ZoneMasker::ZoneMasker(const AzimuthProjector& projector, const Eigen::VectorXd& grid_azimuth_rad,
                       const ZoneMaskerOptions& options)
    : projector_(projector), grid_azimuth_rad_(grid_azimuth_rad), options_(options) {
  options_.Validate();
}

std::vector<SoundZone> ZoneMasker::Zones(const std::vector<const DoaFrame*>& frames) const {
  std::vector<SoundZone> zones;
  for (const DoaFrame* frame : frames) {
    std::vector<double> peaks;
    for (const auto& p : frame->peaks) peaks.push_back(p.azimuth_rad);
    const auto z = ZonesFromWeights(grid_azimuth_rad_, frame->weights, peaks, options_.zones);
    zones.insert(zones.end(), z.begin(), z.end());
  }
  return zones;
}

cv::Mat ZoneMasker::Mask(const std::vector<const DoaFrame*>& frames, const cv::Mat& depth_m) const {
  const std::vector<SoundZone> zones = Zones(frames);
  if (!options_.depth_refined) return ZoneMask(zones, projector_, options_.mask);
  if (depth_m.type() != CV_32FC1) throw InputError("ZoneMasker: depth refinement needs CV_32F depth");
  const auto& cam = projector_.Camera();
  cv::Mat mask(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
  for (const auto& zone : zones) mask |= RefineWithDepth(ZoneMask({zone}, projector_, options_.mask), zone, depth_m);
  return mask;
}

cv::Mat ZoneMasker::RefineWithDepth(const cv::Mat& band, const SoundZone& zone, const cv::Mat& depth_m) const {
  const auto& opt = options_.depth;
  const auto center = projector_.FarFieldPixel(zone.center_rad);
  if (!center || cv::countNonZero(band) == 0) return band;
  // seed: the nearest valid depth around where the sound direction meets the image (near the
  // horizon row, so the floor in front of the camera does not win)
  const int c0 = std::clamp(static_cast<int>(std::lround(center->x() - opt.seed_columns_px / 2)), 0, band.cols - 1);
  const int c1 = std::clamp(static_cast<int>(std::lround(center->x() + opt.seed_columns_px / 2)), 0, band.cols - 1);
  const double half_rows = opt.seed_rows_ratio * band.rows;
  const int r0 = std::clamp(static_cast<int>(std::lround(center->y() - half_rows)), 0, band.rows - 1);
  const int r1 = std::clamp(static_cast<int>(std::lround(center->y() + half_rows)), 0, band.rows - 1);
  float seed_depth = 0.0f;
  cv::Point seed(-1, -1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const float d = depth_m.at<float>(r, c);
      if (d > 0.0f && band.at<std::uint8_t>(r, c) && (seed.x < 0 || d < seed_depth)) {
        seed_depth = d;
        seed = {c, r};
      }
    }
  }
  if (seed.x < 0) return band;  // no depth along the sound direction: keep the whole band
  // the connected pixels of similar depth inside the band
  const double tol = std::max(opt.depth_tolerance_m, opt.depth_tolerance_ratio * seed_depth);
  cv::Mat within = (depth_m > seed_depth - tol) & (depth_m < seed_depth + tol) & band;
  cv::Mat labels;
  cv::connectedComponents(within, labels, 8, CV_32S);
  cv::Mat segment = labels == labels.at<int>(seed);
  if (opt.dilate_px > 0) {
    const int k = 2 * opt.dilate_px + 1;
    cv::dilate(segment, segment, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  }
  return segment & band;
}

}  // namespace doaslam
