// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/geometry/pinhole_camera.hpp"

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

TEST(PinholeCamera, ProjectsKnownPointsAndInvertsUnproject) {
  const PinholeCamera cam{.fx = 500.0, .fy = 400.0, .cx = 320.0, .cy = 240.0};
  // a point 2 m ahead, 0.4 m right and 0.2 m down lands 100 px right and 40 px below the centre
  const Eigen::Vector2d uv = cam.Project({0.4, 0.2, 2.0});
  EXPECT_NEAR(uv.x(), 420.0, 1e-12);
  EXPECT_NEAR(uv.y(), 280.0, 1e-12);
  EXPECT_TRUE(cam.Unproject(uv, 2.0).isApprox(Eigen::Vector3d(0.4, 0.2, 2.0), 1e-12));
}

TEST(PinholeCamera, ValidateNamesFieldAndRule) {
  PinholeCamera cam;
  cam.fx = -1.0;
  ExpectErrorContaining<ConfigError>([&] { cam.Validate(); },
                                     {"PinholeCamera::fx = -1; violated: 1 <= fx <= 1e+06"});
}

}  // namespace
}  // namespace doaslam
