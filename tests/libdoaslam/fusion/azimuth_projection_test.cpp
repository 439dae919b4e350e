// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/azimuth_projection.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/audio/array_geometry.hpp"

namespace doaslam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const PinholeCamera kCam{.width = 640, .height = 480, .fx = 500.0, .fy = 500.0, .cx = 320.0, .cy = 240.0};

// With the array's axes aligned to the camera (x forward = optical axis, y left = -x_cam) and no
// offset, azimuth theta lands on u = cx - fx tan(theta): left of the centre for a source on the left.
TEST(AzimuthProjector, FarFieldColumnIsCxMinusFxTanTheta) {
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
  cam_from_array.translation().setZero();
  const AzimuthProjector projector(kCam, cam_from_array);
  for (double deg : {-40.0, -15.0, 0.0, 5.0, 30.0}) {
    ASSERT_TRUE(projector.FarFieldColumn(deg * kDeg).has_value());
    EXPECT_NEAR(*projector.FarFieldColumn(deg * kDeg), 320.0 - 500.0 * std::tan(deg * kDeg), 1e-9) << deg;
  }
  EXPECT_FALSE(projector.FarFieldColumn(120.0 * kDeg).has_value());  // behind the camera
  EXPECT_FALSE(projector.FarFieldColumn(-95.0 * kDeg).has_value());
}

// A source 2 m away at 30 deg left of a camera whose array is 74 mm above and 0.1 m to the right:
// the column at the source's true depth equals the projection of the source point itself.
TEST(AzimuthProjector, ColumnAtDepthIsExactWithTheOffset) {
  Eigen::Isometry3d cam_from_array = AzureKinectCamFromArray();
  cam_from_array.translation() = Eigen::Vector3d(0.1, -0.074, 0.02);
  const AzimuthProjector projector(kCam, cam_from_array);
  const double az = 30.0 * kDeg, range_m = 2.0;
  const Eigen::Vector3d p_in_cam = cam_from_array * (range_m * DirectionInArray(az));
  const auto u = projector.ColumnAtDepth(az, p_in_cam.z());
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(*u, kCam.Project(p_in_cam).x(), 1e-9);
  // the far-field column differs by the parallax of the offset o: fx (o_x - o_z d_x / d_z) / z
  const Eigen::Vector3d o = cam_from_array.translation();
  const Eigen::Vector3d d = cam_from_array.linear() * DirectionInArray(az);
  EXPECT_NEAR(*u - *projector.FarFieldColumn(az), 500.0 * (o.x() - o.z() * d.x() / d.z()) / p_in_cam.z(), 1e-9);
  EXPECT_FALSE(projector.ColumnAtDepth(az, 0.0).has_value());
}

TEST(DirectionInArray, ConventionCounterClockwiseFromForward) {
  EXPECT_TRUE(DirectionInArray(0.0).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(DirectionInArray(90.0 * kDeg).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(DirectionInArray(0.0, 90.0 * kDeg).isApprox(Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace doaslam
