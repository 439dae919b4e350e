// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/pnp_ransac.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::vo {
namespace {

using doaslam::testing::ExpectErrorContaining;

// the sp scenarios' camera: 60 deg vertical field of view at 640 x 480
PinholeCamera SimCamera() {
  PinholeCamera cam;
  cam.fx = cam.fy = 415.692;
  return cam;
}

struct Correspondences {
  std::vector<Eigen::Vector3d> p_in_world;
  std::vector<Eigen::Vector2d> uv;
};

// Map points of a floor 0.5 m below a camera pitched down by 8 deg, seen in the right third of
// the image (the part a sound zone over the left two thirds leaves): each point is off by
// `depth_noise_m` (std of z, along its ray) as depth from an RGB-D camera is, and its pixel by
// 0.5 px; the world frame is an earlier camera pose.
Correspondences FloorView(const Eigen::Isometry3d& cam_from_world, double depth_noise_m,
                          std::mt19937& rng) {
  const PinholeCamera cam = SimCamera();
  const double pitch_rad = 8.0 * M_PI / 180.0;
  std::uniform_real_distribution<double> u(400.0, 620.0);
  std::uniform_real_distribution<double> v(260.0, 460.0);
  std::normal_distribution<double> depth_noise(0.0, depth_noise_m);
  std::normal_distribution<double> noise_px(0.0, 0.5);
  const Eigen::Vector3d up_in_cam(0.0, -std::cos(pitch_rad), -std::sin(pitch_rad));
  Correspondences c;
  while (c.uv.size() < 150) {
    const Eigen::Vector2d px(u(rng), v(rng));
    const Eigen::Vector3d ray((px.x() - cam.cx) / cam.fx, (px.y() - cam.cy) / cam.fy, 1.0);
    const double down = -ray.dot(up_in_cam);  // metres of descent per unit of z along the ray
    if (down < 0.1) continue;
    const double z_m = 0.5 / down;
    c.p_in_world.push_back(cam_from_world.inverse() * (ray * (z_m + depth_noise(rng))));
    c.uv.push_back(px + Eigen::Vector2d(noise_px(rng), noise_px(rng)));
  }
  return c;
}

Eigen::Isometry3d SomePose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.06, 0.01, -0.03);
  return T;
}

// Floor points with 2 cm of depth noise are near-planar: OpenCV's default refit (DLT start, then
// LM) puts them behind the camera in 2 of these 40 draws (seeds 10, 26); every draw must give the
// true pose.
TEST(SolvePnpRansac, NearPlanarFloorGivesThePoseWithThePointsInFront) {
  const Eigen::Isometry3d truth = SomePose();
  for (int seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    const Correspondences c = FloorView(truth, 0.02, rng);
    const auto pnp = SolvePnpRansac(c.p_in_world, c.uv, SimCamera(), 3.0, 200, 10);
    ASSERT_TRUE(pnp.has_value()) << "seed " << seed;
    EXPECT_GE(pnp->inliers.size(), 140u) << "seed " << seed;
    const Eigen::Isometry3d error = pnp->cam_from_world * truth.inverse();
    EXPECT_LT(error.translation().norm(), 0.02) << "seed " << seed;
    EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI, 0.5) << "seed " << seed;
  }
}

TEST(SolvePnpRansac, LeavesWrongCorrespondencesOut) {
  std::mt19937 rng(7);
  const Eigen::Isometry3d truth = SomePose();
  Correspondences c = FloorView(truth, 0.05, rng);
  // every third correspondence gets a random pixel of the same part of the image
  std::uniform_real_distribution<double> u(400.0, 620.0);
  std::uniform_real_distribution<double> v(260.0, 460.0);
  for (std::size_t i = 0; i < c.uv.size(); i += 3) c.uv[i] = Eigen::Vector2d(u(rng), v(rng));
  const auto pnp = SolvePnpRansac(c.p_in_world, c.uv, SimCamera(), 3.0, 200, 10);
  ASSERT_TRUE(pnp.has_value());
  const Eigen::Isometry3d error = pnp->cam_from_world * truth.inverse();
  EXPECT_LT(error.translation().norm(), 0.02);
  int wrong_kept = 0;
  for (int i : pnp->inliers) wrong_kept += i % 3 == 0 ? 1 : 0;
  EXPECT_LE(wrong_kept, 2);
  EXPECT_GE(pnp->inliers.size(), 90u);
}

TEST(SolvePnpRansac, TooFewCorrespondencesGiveNothingAndMismatchedOnesAreAnError) {
  std::mt19937 rng(3);
  Correspondences c = FloorView(SomePose(), 0.02, rng);
  EXPECT_FALSE(SolvePnpRansac(c.p_in_world, c.uv, SimCamera(), 3.0, 200, 200).has_value());
  c.uv.pop_back();
  ExpectErrorContaining<InputError>(
      [&] { SolvePnpRansac(c.p_in_world, c.uv, SimCamera(), 3.0, 200, 10); },
      {"SolvePnpRansac: " + std::to_string(c.p_in_world.size()) + " points but " +
       std::to_string(c.uv.size()) + " pixels"});
  c.p_in_world.resize(4);
  c.uv.resize(4);
  EXPECT_FALSE(SolvePnpRansac(c.p_in_world, c.uv, SimCamera(), 3.0, 200, 4).has_value());
}

}  // namespace
}  // namespace doaslam::vo
