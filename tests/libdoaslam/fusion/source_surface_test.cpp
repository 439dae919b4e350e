// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/source_surface.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/error.hpp"
#include "doaslam/fusion/zone_masker.hpp"
#include "support/box_scene.hpp"
#include "support/doa_frames.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const PinholeCamera kCam = test::BoxScene::Camera();
using doaslam::testing::AzimuthGrid;
using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::PeakAt;
using test::BoxScene;

SoundZone ZoneAround(double azimuth_rad, double half_width_deg = 10.0) {
  return {.center_rad = azimuth_rad, .low_rad = azimuth_rad - half_width_deg * kDeg,
          .high_rad = azimuth_rad + half_width_deg * kDeg};
}

// The floor at the bottom of the image (about 1.3 m away) is nearer than the box (2 m) standing on
// it; the search must return the box's front, not the floor.
TEST(FindSourceSurface, ReturnsTheBoxNotTheNearerFloor) {
  for (double pitch_deg : {0.0, 8.0}) {
    const BoxScene scene{.pitch_deg = pitch_deg};
    const cv::Mat depth = scene.Render();
    ASSERT_LT(depth.at<float>(kCam.height - 1, 320), 1.5f) << "the floor must be nearer than the box";
    Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
    const AzimuthProjector projector(kCam, cam_from_array);
    const auto surface = FindSourceSurface(depth, projector, ZoneAround(0.0));
    ASSERT_TRUE(surface.has_value()) << pitch_deg;
    // the box's face has camera depth 2 m at the horizon and within 2 m * (1 +- tan(pitch) 0.35 / 2)
    EXPECT_NEAR(surface->range_m, scene.box_depth_m, 0.04 * scene.box_depth_m) << pitch_deg;
    EXPECT_GT(surface->pixel.y, 240) << "the box is below the horizon";
  }
}

// An AGV passing 0.4 m in front of a camera 0.7 m above the floor: its front face (0.4 m high) is
// below the field of view and only its top is seen, with the wall 5 m away above it. Upright
// surfaces alone give the wall; with the floor plane the top, lying 0.4 m above the floor, is the
// source's surface, and the depth-refined zone covers the top and leaves the wall.
TEST(FindSourceSurface, ARobotSeenOnlyFromAboveIsFoundOnItsTop) {
  const BoxScene scene{.pitch_deg = 5.0, .box_depth_m = 0.4, .box_half_width_m = 0.45, .box_length_m = 0.9};
  const cv::Mat depth = scene.Render();
  ASSERT_GT(depth.at<float>(kCam.height - 1, 320), scene.box_depth_m) << "the front face must be out of view";
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
  cam_from_array.translation().setZero();
  const AzimuthProjector projector(kCam, cam_from_array);
  const auto upright_only = FindSourceSurface(depth, projector, ZoneAround(0.0));
  ASSERT_TRUE(upright_only.has_value());
  EXPECT_GT(upright_only->range_m, 4.5) << "without the floor: the wall";

  const auto floor = EstimateFloor(depth, kCam);
  ASSERT_TRUE(floor.has_value());
  const auto surface = FindSourceSurface(depth, projector, ZoneAround(0.0), {}, &*floor);
  ASSERT_TRUE(surface.has_value());
  EXPECT_GE(surface->range_m, scene.box_depth_m);
  EXPECT_LE(surface->range_m, scene.box_depth_m + scene.box_length_m);
  EXPECT_GT(surface->pixel.y, kCam.cy) << "the top is below the horizon";

  ZoneMaskerOptions options{.zones = {.adaptive = false, .min_half_width_deg = 10.0}, .depth_refined = true};
  const DoaFrame frame = PeakAt(0.0);
  const cv::Mat mask = ZoneMasker(projector, AzimuthGrid(), options).Compute({&frame}, depth).mask;
  const cv::Mat top = cv::abs(floor->HeightMap(depth, kCam) - scene.box_height_m) < 0.02;
  ASSERT_GT(cv::countNonZero(top), 20000);
  EXPECT_GE(cv::countNonZero(mask & top), 0.9 * cv::countNonZero(top));
  const cv::Mat wall = depth > 4.9f;
  EXPECT_LE(cv::countNonZero(mask & wall), 0.02 * cv::countNonZero(wall));
}

// No upright surface with depth along the direction (an empty depth image), or a direction behind
// the camera: no surface.
TEST(FindSourceSurface, NothingWithoutDepthOrBehindTheCamera) {
  const AzimuthProjector projector(kCam, AzureKinectCamFromArray());
  EXPECT_FALSE(FindSourceSurface(cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f)), projector, ZoneAround(0.0)).has_value());
  EXPECT_FALSE(FindSourceSurface(BoxScene{}.Render(), projector, ZoneAround(150.0 * kDeg)).has_value());
  ExpectErrorContaining<InputError>(
      [&] { FindSourceSurface(cv::Mat(240, 320, CV_32F, cv::Scalar(1.0f)), projector, ZoneAround(0.0)); },
      {"FindSourceSurface: depth must be CV_32F metres of 640x480", "got 320x240"});
  ExpectErrorContaining<ConfigError>(
      [&] { FindSourceSurface(BoxScene{}.Render(), projector, ZoneAround(0.0), {.min_surface_px = 0}); },
      {"SourceSurfaceOptions::min_surface_px = 0", "violated: min_surface_px >= 1"});
}

// A robot entering the view from the left: the DOA points at its centre, 45 deg left and outside
// the 37.6 deg half field of view, and the zone (30-60 deg) reaches the image's left border. The
// surface is found at that border, on the visible part of the box.
TEST(FindSourceSurface, FindsARobotWhoseCentreIsOutsideTheView) {
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
  cam_from_array.translation().setZero();
  const AzimuthProjector projector(kCam, cam_from_array);
  const double depth_m = 1.0, x_m = -depth_m * std::tan(45.0 * kDeg);
  const BoxScene scene{.box_center_x_m = x_m, .box_depth_m = depth_m, .box_half_width_m = 0.6};
  ASSERT_LT(kCam.cx - kCam.fx * std::tan(45.0 * kDeg), 0.0);
  const auto surface = FindSourceSurface(scene.Render(), projector, ZoneAround(45.0 * kDeg, 15.0));
  ASSERT_TRUE(surface.has_value());
  EXPECT_LT(surface->pixel.x, 20);
  // the border column sees the box's face at lateral offset (0 - cx) / fx * depth
  EXPECT_NEAR(surface->range_m, std::hypot(depth_m, -kCam.cx / kCam.fx * depth_m), 0.04);
}

// The array mounted upside down (turned about its x axis): azimuths mirror, so a source behind
// the camera at -100 deg lies to the left. Its zone (-175 to -25 deg) reaches into the view at the
// left border, where a box's edge is (columns 0-20); the surface is looked for there, not at the
// band's inner edge (column 86), where only the far wall is.
TEST(FindSourceSurface, ASourceBehindTheCameraIsLookedForOnTheSideItLiesTowards) {
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray() * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  cam_from_array.translation().setZero();
  const AzimuthProjector projector(kCam, cam_from_array);
  ASSERT_FALSE(projector.FarFieldColumn(-100.0 * kDeg).has_value()) << "the centre is behind the camera";
  ASSERT_LT(*projector.FarFieldColumn(-30.0 * kDeg), kCam.cx) << "negative azimuths lie to the left";
  const double depth_m = 1.0;
  const double left_m = (-100.0 - kCam.cx) / kCam.fx * depth_m, right_m = (20.0 - kCam.cx) / kCam.fx * depth_m;
  const BoxScene scene{.box_center_x_m = 0.5 * (left_m + right_m), .box_depth_m = depth_m,
                       .box_half_width_m = 0.5 * (right_m - left_m)};
  const auto surface = FindSourceSurface(scene.Render(), projector, ZoneAround(-100.0 * kDeg, 75.0));
  ASSERT_TRUE(surface.has_value());
  EXPECT_LE(surface->pixel.x, 20);
  EXPECT_NEAR(surface->range_m, std::hypot(depth_m, right_m), 0.1) << "the box, not the wall 5 m away";
}

// A box 0.9 m wide (an AGV side-on) 2 m straight ahead, and one 1.6 m ahead and 0.25 m to the
// left; the DOA zone alone is +-5 deg and the floor at the bottom of the image is nearer than the
// box. The range-aware zone spans the box's projected columns cx + fx (x_c -+ w) / Z: centred to
// within 3 px on each edge; off-centre, where the zone (which assumes the face is seen square-on)
// is symmetric about the direction but the box is not, its width to within 3 % and each edge to
// within 8 px.
TEST(ZoneMasker, RangeAwareZoneSpansTheProjectedBox) {
  struct Case {
    double x_m, depth_m, edge_tolerance_px;
  };
  for (const Case& c : {Case{0.0, 2.0, 3.0}, Case{-0.25, 1.6, 8.0}}) {
    const BoxScene scene{.box_center_x_m = c.x_m, .box_depth_m = c.depth_m};
    Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
    cam_from_array.translation().setZero();  // the array at the camera's centre: one azimuth for both
    const AzimuthProjector projector(kCam, cam_from_array);
    const ZoneMasker masker(projector, AzimuthGrid(),
                            {.zones = {.adaptive = false, .min_half_width_deg = 5.0},
                             .source_radius_m = scene.box_half_width_m});
    const DoaFrame frame = PeakAt(std::atan2(-c.x_m, c.depth_m));  // array y is left = -x_cam
    const auto result = masker.Compute({&frame}, scene.Render());
    cv::Mat cols;
    cv::findNonZero(result.mask.row(0), cols);
    ASSERT_FALSE(cols.empty());
    const cv::Rect span = cv::boundingRect(cols);
    const double box_first = kCam.cx + kCam.fx * (c.x_m - scene.box_half_width_m) / c.depth_m;
    const double box_last = kCam.cx + kCam.fx * (c.x_m + scene.box_half_width_m) / c.depth_m;
    EXPECT_NEAR(span.x, box_first, c.edge_tolerance_px) << c.x_m;
    EXPECT_NEAR(span.x + span.width - 1, box_last, c.edge_tolerance_px) << c.x_m;
    EXPECT_NEAR(span.width - 1, box_last - box_first, 0.03 * (box_last - box_first)) << c.x_m;
    // the DOA zone alone is far narrower: the widening made the difference
    EXPECT_GT(span.width, 2 * kCam.fx * std::tan(5.0 * kDeg) + 40) << c.x_m;
  }
}

// A robot heard 42 deg to the right, its centre outside the 32.6 deg half field of view, its left
// part in the image (columns 545-639): the DOA zone (+-8 deg) lies wholly outside the view. The
// surface is looked for as far as the widening could reach, at the right border, and the zone
// widened to the robot's range then masks the part of it in view.
TEST(ZoneMasker, RobotHeardJustOutsideTheViewIsMaskedAtTheBorder) {
  const double depth_m = 1.0, x_m = depth_m * std::tan(42.0 * kDeg);
  const BoxScene scene{.box_center_x_m = x_m, .box_depth_m = depth_m};
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
  cam_from_array.translation().setZero();
  const AzimuthProjector projector(kCam, cam_from_array);
  const ZoneMaskerOptions options{.zones = {.adaptive = false, .min_half_width_deg = 8.0}};
  const DoaFrame frame = PeakAt(-42.0 * kDeg);  // array y is left = -x_cam
  ASSERT_FALSE(ZoneColumns(ZoneAround(-42.0 * kDeg, 8.0), projector).has_value())
      << "the zone itself must lie outside the view";
  const cv::Mat mask = ZoneMasker(projector, AzimuthGrid(), options).Compute({&frame}, scene.Render()).mask;
  const int box_first = static_cast<int>(std::ceil(kCam.cx + kCam.fx * (x_m - scene.box_half_width_m) / depth_m));
  const cv::Mat box_columns = mask.row(420).colRange(box_first, kCam.width);  // a row of the face
  EXPECT_GE(cv::countNonZero(box_columns), 0.8 * box_columns.cols);
  EXPECT_EQ(cv::countNonZero(mask.row(420).colRange(0, box_first - 20)), 0);
}

// Five sources across the view would mask nearly every column; the bands are narrowed about their
// centres until they cover max_band_fraction of the columns, and every source keeps its centre.
TEST(ZoneMasker, FullHeightBandsLeaveBackgroundToTrack) {
  const AzimuthProjector projector(kCam, AzureKinectCamFromArray());
  const ZoneMasker masker(projector, AzimuthGrid(),
                          {.zones = {.adaptive = false, .min_half_width_deg = 8.0}, .max_band_fraction = 0.5});
  std::vector<DoaFrame> frames;
  for (double deg : {-30.0, -15.0, 0.0, 15.0, 30.0}) frames.push_back(PeakAt(deg * kDeg));
  std::vector<const DoaFrame*> pointers;
  for (const auto& f : frames) pointers.push_back(&f);
  const auto result = masker.Compute(pointers, cv::Mat());
  const double fraction = cv::countNonZero(result.mask.row(0)) / 640.0;
  EXPECT_LE(fraction, 0.5);
  EXPECT_GT(fraction, 0.45);
  for (const auto& zone : result.zones) {
    const auto u = projector.FarFieldColumn(zone.center_rad);
    EXPECT_EQ(result.mask.at<std::uint8_t>(0, static_cast<int>(std::lround(*u))), 255);
    EXPECT_LT(zone.high_rad - zone.low_rad, 16.0 * kDeg);
  }
}

// Depth of another size or type than the camera's is refused with the rule in the message.
TEST(ZoneMasker, RejectsDepthOfAnotherSizeOrType) {
  const ZoneMasker masker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), {});
  const DoaFrame frame = PeakAt(0.0);
  const std::pair<cv::Mat, std::string> cases[] = {
      {cv::Mat(240, 320, CV_32F, cv::Scalar(1.0f)), "got 320x240"},
      {cv::Mat(480, 640, CV_16U, cv::Scalar(1000)), "got 640x480 of another type"}};
  for (const auto& c : cases) {
    ExpectErrorContaining<InputError>([&] { masker.Compute({&frame}, c.first); },
                                      {"ZoneMasker: depth must be CV_32F metres of 640x480", c.second});
  }
}

}  // namespace
}  // namespace doaslam
