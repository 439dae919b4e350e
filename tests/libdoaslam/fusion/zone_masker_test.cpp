// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/zone_masker.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/error.hpp"
#include "doaslam/fusion/method.hpp"
#include "support/doa_frames.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::AzimuthGrid;
using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::PeakAt;

constexpr double kDeg = std::numbers::pi / 180.0;
const PinholeCamera kCam{.width = 320, .height = 240, .fx = 250.0, .fy = 250.0, .cx = 159.5, .cy = 119.5};

TEST(MethodSpec, NamesRoundTripAndBadNamesAreExplained) {
  for (const auto& spec : DefaultMethods()) EXPECT_EQ(ParseMethod(spec.Name()), spec) << spec.Name();
  EXPECT_EQ(ParseMethod("vo+doa:srp-phat").doa, DoaMethod::kSrpPhat);
  EXPECT_EQ(ParseMethod("doaslam").mask, MaskSource::kAdaptiveZones);
  EXPECT_TRUE(ParseMethod("doaslam+depth").UsesDoa());
  EXPECT_FALSE(ParseMethod("vo+oracle").UsesDoa());
  const MethodSpec confirmed = ParseMethod("vo+doa+confirmed:music");
  EXPECT_EQ(confirmed, (MethodSpec{.mask = MaskSource::kFixedZones, .doa = DoaMethod::kMusic,
                                   .confirmed = true}));
  EXPECT_EQ(confirmed.Name(), "vo+doa+confirmed:music");
  EXPECT_EQ(ParseMethod("vo+oracle+confirmed").Name(), "vo+oracle+confirmed");
  EXPECT_FALSE(ParseMethod("doaslam").confirmed);
  ExpectErrorContaining<InputError>([] { ParseMethod("vo+confirmed"); },
                                    {"method 'vo+confirmed': 'vo' has no mask for '+confirmed'"});
  ExpectErrorContaining<InputError>([] { ParseMethod("orbslam"); },
                                    {"unknown method 'orbslam'", "doaslam+depth"});
  ExpectErrorContaining<InputError>([] { ParseMethod("vo:music"); },
                                    {"method 'vo:music'", "'vo' uses no DOA localiser"});
  ExpectErrorContaining<InputError>(
      [] { ParseMethod("vo+doa:beamformer"); },
      {"method 'vo+doa:beamformer': unknown DOA localiser 'beamformer'", "srp-phat"});
}

TEST(ZoneMasker, UnionOfTheZonesOfAllFrames) {
  const ZoneMasker masker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(),
                          {.zones = {.adaptive = false, .min_half_width_deg = 5.0}});
  const DoaFrame left = PeakAt(20.0 * kDeg), right = PeakAt(-20.0 * kDeg);
  const cv::Mat mask = masker.Compute({&left, &right}, cv::Mat()).mask;
  // 20 deg left: columns around cx - fx tan(20) = 68.5; 20 deg right: 250.5
  EXPECT_EQ(mask.at<std::uint8_t>(10, 69), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(200, 250), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(100, 160), 0);
  EXPECT_EQ(cv::countNonZero(masker.Compute({}, cv::Mat()).mask), 0);
}

// A robot 2 m away in front of a wall 5 m away: the depth-refined zone keeps the robot's pixels
// and gives the wall on both sides of it back to the odometry.
TEST(ZoneMasker, DepthRefinementKeepsTheSourceSegmentOnly) {
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(5.0f));
  const cv::Rect robot(55, 90, 28, 60);  // around column 68.5, across the horizon row 119.5
  depth(robot).setTo(2.0f);
  ZoneMaskerOptions options{.zones = {.adaptive = false, .min_half_width_deg = 15.0}, .depth_refined = true};
  options.depth.dilate_px = 0;
  const ZoneMasker masker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), options);
  const DoaFrame frame = PeakAt(20.0 * kDeg);
  const cv::Mat mask = masker.Compute({&frame}, depth).mask;
  EXPECT_EQ(cv::countNonZero(mask(robot)), robot.area());
  EXPECT_EQ(cv::countNonZero(mask), robot.area());
  // without refinement the whole band, wall included, is masked
  options.depth_refined = false;
  const cv::Mat band = ZoneMasker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), options).Compute({&frame}, depth).mask;
  EXPECT_GT(cv::countNonZero(band), 3 * robot.area());
  // no depth along the direction: the band is kept
  EXPECT_EQ(cv::countNonZero(masker.Compute({&frame}, cv::Mat(240, 320, CV_32F, cv::Scalar(0.0f))).mask),
            cv::countNonZero(band));
}

// A robot 1 m away whose top recedes to 1.6 m and whose face reaches past the zone's band: the
// segment takes its body up to far_extent_m behind the face, and the band widened by band_scale
// lets it reach the robot's far side; the wall 5 m away stays unmasked.
TEST(ZoneMasker, DepthRefinementTakesTheRobotsTopAndTheSidePastTheZone) {
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(5.0f));
  const cv::Rect face(40, 120, 160, 80), top(40, 90, 160, 30);
  depth(face).setTo(1.0f);
  for (int r = top.y; r < top.y + top.height; ++r) {
    depth(cv::Rect(top.x, r, top.width, 1)).setTo(1.6f - 0.6f * static_cast<float>(r - top.y) / 29.0f);
  }
  ZoneMaskerOptions options{.zones = {.adaptive = false, .min_half_width_deg = 15.0}, .depth_refined = true};
  options.depth.dilate_px = 0;
  // band: columns 0-156, azimuth 20 +- atan(0.35 m / 1 m) = 0.7-39.3 deg (range-aware)
  const DoaFrame frame = PeakAt(20.0 * kDeg);
  const cv::Mat mask =
      ZoneMasker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), options).Compute({&frame}, depth).mask;
  EXPECT_EQ(cv::countNonZero(mask(face)), face.area());
  EXPECT_EQ(cv::countNonZero(mask(top)), top.area());
  EXPECT_EQ(cv::countNonZero(mask), face.area() + top.area());
  // the paper-like cut (the band itself, +-0.25 m of the face) misses the far top and the side
  options.depth.far_extent_m = 0.0;
  options.depth.band_scale = 1.0;
  const cv::Mat tight =
      ZoneMasker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), options).Compute({&frame}, depth).mask;
  EXPECT_LT(cv::countNonZero(tight(top)), top.area() / 2);
  EXPECT_EQ(cv::countNonZero(tight(cv::Rect(160, 120, 40, 80))), 0);
}

// A robot standing on the floor 2 m away, the camera 0.6 m above the floor: the floor beside the
// robot lies within the depth window of the robot's face, and drop_floor keeps it out of the
// segment (the face's bottom rows, next to the floor, may go with it; the dilation restores them).
TEST(ZoneMasker, DepthRefinementLeavesTheFloorBesideTheRobot) {
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(5.0f));
  for (int v = 120; v < 240; ++v) {
    depth.row(v).setTo(std::min(5.0f, static_cast<float>(0.6 * kCam.fy / (v - kCam.cy))));
  }
  const cv::Rect face(55, 130, 28, 65);  // bottom row 194: where the floor is 2 m away
  depth(face).setTo(2.0f);
  ZoneMaskerOptions options{.zones = {.adaptive = false, .min_half_width_deg = 15.0}, .depth_refined = true};
  options.depth.dilate_px = 0;
  const DoaFrame frame = PeakAt(20.0 * kDeg);
  const cv::Rect beside(face.x + face.width, 176, 40, 19);  // floor at 1.8-2.7 m right of the robot
  const auto masked = [&](bool drop_floor) {
    options.depth.drop_floor = drop_floor;
    return ZoneMasker(AzimuthProjector(kCam, AzureKinectCamFromArray()), AzimuthGrid(), options).Compute({&frame}, depth).mask;
  };
  const cv::Mat with_floor = masked(false), without = masked(true);
  EXPECT_EQ(cv::countNonZero(with_floor(beside)), beside.area());
  EXPECT_EQ(cv::countNonZero(without(beside)), 0);
  EXPECT_GE(cv::countNonZero(without(face)), face.area() - 3 * face.width);
  EXPECT_EQ(cv::countNonZero(without(cv::Rect(0, 0, 320, 120))), 0);  // the wall above the horizon
}

}  // namespace
}  // namespace doaslam
