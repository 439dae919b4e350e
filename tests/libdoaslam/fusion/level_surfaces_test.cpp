// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/level_surfaces.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/box_scene.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;
using test::BoxScene;

constexpr double kDeg = std::numbers::pi / 180.0;

std::optional<FloorPlane> FloorOf(const cv::Mat& depth) {
  const PinholeCamera cam = BoxScene::Camera();
  return EstimateFloor(depth, cam);
}

// the scene's up (-y) in the camera frame of a camera pitched down by pitch_deg
Eigen::Vector3d TrueUp(double pitch_deg) {
  return {0.0, -std::cos(pitch_deg * kDeg), -std::sin(pitch_deg * kDeg)};
}

TEST(EstimateFloor, FindsTheFloorUnderAPitchedCamera) {
  for (double pitch_deg : {0.0, 8.0}) {
    const BoxScene scene{.pitch_deg = pitch_deg};
    const auto floor = FloorOf(scene.Render());
    ASSERT_TRUE(floor.has_value()) << pitch_deg;
    EXPECT_NEAR(floor->camera_height_m, scene.camera_height_m, 0.01) << pitch_deg;
    EXPECT_LT(std::acos(std::min(1.0, floor->up_in_cam.dot(TrueUp(pitch_deg)))), 1.0 * kDeg)
        << pitch_deg;
  }
}

// A box 1.2 m wide whose top, 0.3 m below the camera, starts 0.3 m in front of it: the top fills
// four times as much of the image as the floor beside and beyond it, and the floor is still the
// lower plane.
TEST(EstimateFloor, PrefersTheFloorToALargerRobotTop) {
  const BoxScene scene{
      .pitch_deg = 5.0, .box_depth_m = 0.3, .box_half_width_m = 0.6, .box_length_m = 1.2};
  const cv::Mat depth = scene.Render();
  const FloorPlane truth{.up_in_cam = TrueUp(scene.pitch_deg),
                         .camera_height_m = scene.camera_height_m};
  const cv::Mat height = truth.HeightMap(depth, BoxScene::Camera());
  const int on_floor = cv::countNonZero(cv::abs(height) < 0.01);
  const int on_top = cv::countNonZero(cv::abs(height - scene.box_height_m) < 0.01);
  ASSERT_GT(on_top, on_floor) << "the top must fill more of the image than the floor";
  ASSERT_GT(on_floor, 5000);
  const auto floor = FloorOf(depth);
  ASSERT_TRUE(floor.has_value());
  EXPECT_NEAR(floor->camera_height_m, scene.camera_height_m, 0.01);
}

// A wall alone has no level pixels; a single sloping surface with a nearer face below its plane
// (something seen through it) is not a floor.
TEST(EstimateFloor, NoFloorWithoutLevelPixelsOrWithPointsBelowIt) {
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(3.0f));
  EXPECT_FALSE(FloorOf(depth).has_value());
  for (int r = 180; r < 240; ++r)
    depth.row(r).setTo(2.6f - 1.2f * static_cast<float>(r - 180) / 59.0f);
  depth.rowRange(240, 400).setTo(1.4f);
  EXPECT_FALSE(FloorOf(depth).has_value());
  const PinholeCamera cam = BoxScene::Camera();
  ExpectErrorContaining<ConfigError>([&] { EstimateFloor(depth, cam, {.iterations = 0}); },
                                     {"FloorOptions::iterations = 0",
                                      "violated: 1 <= iterations <= 10000"});
}

TEST(FloorPlane, HeightMapIsTheHeightOfEachPixelsPoint) {
  const PinholeCamera cam = BoxScene::Camera();
  const FloorPlane plane{.up_in_cam = TrueUp(8.0), .camera_height_m = 0.7};
  cv::Mat depth = BoxScene{.pitch_deg = 8.0}.Render();
  depth.at<float>(10, 20) = 0.0f;
  const cv::Mat height = plane.HeightMap(depth, cam);
  for (const cv::Point px :
       {cv::Point(0, 0), cv::Point(320, 300), cv::Point(639, 479), cv::Point(100, 400)}) {
    const double expected =
        plane.HeightOf(cam.Unproject(Eigen::Vector2d(px.x, px.y), depth.at<float>(px)));
    EXPECT_NEAR(height.at<float>(px), expected, 1e-5) << px;
  }
  EXPECT_EQ(height.at<float>(10, 20), 0.0f);
  // the floor at the bottom of the image is at height 0, the box's face between 0 and 0.4 m
  EXPECT_NEAR(height.at<float>(479, 20), 0.0, 1e-3);
  EXPECT_GT(height.at<float>(300, 320), 0.0);
  EXPECT_LT(height.at<float>(300, 320), 0.4);
}

}  // namespace
}  // namespace doaslam
