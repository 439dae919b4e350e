// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/scenario_motion.hpp"

#include <gtest/gtest.h>

#include "doaslam/sim/procedural_texture.hpp"
#include "support/temp_dir.hpp"

namespace doaslam::sim {
namespace {

double Radius(const Eigen::Vector3d& size_m) { return 0.5 * std::hypot(size_m.x(), size_m.y()); }

TEST(ScenarioMotion, RandomWalksKeepClearOfWallsClutterAndEachOther) {
  const dataset::Scenario s = dataset::BuiltinScenario("crowded");
  const ScenarioMotion motion = PlanScenarioMotion(s);
  ASSERT_EQ(motion.robots.size(), s.robots.size());
  double travelled_m = 0.0;
  for (double t = 0.0; t <= s.duration_s; t += 0.05) {
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const Eigen::Vector2d p = motion.robots[i].Position(t);
      const double r = Radius(s.robots[i].size_m);
      EXPECT_GE(std::min({p.x(), p.y(), s.room.size_m.x() - p.x(), s.room.size_m.y() - p.y()}),
                r - 1e-9);
      for (const auto& c : s.clutter) {
        if (c.kind == dataset::ClutterKind::kPoster) continue;
        EXPECT_GT((p - c.position_m).norm(), r) << "robot " << i << " in clutter at t = " << t;
      }
      // walkers avoid every other body; the scripted cylinder is avoided by them
      for (std::size_t j = 0; j < i; ++j) {
        const double gap = (p - motion.robots[j].Position(t)).norm();
        EXPECT_GT(gap, 0.9 * (r + Radius(s.robots[j].size_m)))
            << i << " meets " << j << " at " << t;
      }
      travelled_m += 0.05 * motion.robots[i].Velocity(t).norm();
    }
  }
  EXPECT_GT(travelled_m, 20.0);
}

TEST(ScenarioMotion, SameSeedSamePlanOtherSeedOtherPlan) {
  dataset::Scenario s = dataset::BuiltinScenario("sp2");
  const auto a = PlanScenarioMotion(s), b = PlanScenarioMotion(s);
  s.seed = 99;
  const auto c = PlanScenarioMotion(s);
  EXPECT_EQ(a.robots[0].Position(7.3), b.robots[0].Position(7.3));
  EXPECT_NE(a.robots[0].Position(7.3), c.robots[0].Position(7.3));
}

TEST(ScenarioMotion, CameraLooksAlongTheRigHeadingPitchedDown) {
  const dataset::Scenario s = dataset::BuiltinScenario("sp4");  // rig at (3, 0.8), yaw 90
  const ScenarioMotion motion = PlanScenarioMotion(s);
  const Eigen::Isometry3d world_from_cam = motion.WorldFromCam(1.0);
  const Eigen::Vector3d forward = world_from_cam.linear().col(2),
                        down = world_from_cam.linear().col(1);
  EXPECT_GT(forward.y(), 0.98);  // optical axis along world +y
  EXPECT_LT(forward.z(), -0.1);  // pitched down by 8 degrees
  EXPECT_LT(down.z(), -0.98);    // image y points down
  EXPECT_NEAR(world_from_cam.translation().z(), s.rig.camera_height_m, 1e-12);
  // array 74 mm above the camera
  EXPECT_NEAR((motion.WorldFromArray(1.0).translation() - world_from_cam.translation()).norm(),
              0.074, 1e-9);
}

TEST(ProceduralTexture, SeededAndTextured) {
  const dataset::SurfaceLook look{.rgb = {0.5, 0.4, 0.3}, .texture = dataset::TextureKind::kBlocks};
  const cv::Mat a = ProceduralTexture(look, 128, 128, 3), b = ProceduralTexture(look, 128, 128, 3);
  const cv::Mat c = ProceduralTexture(look, 128, 128, 4);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  EXPECT_GT(stddev[0], 20.0);  // contrast for feature detectors
  const cv::Mat plain = ProceduralTexture({.texture = dataset::TextureKind::kPlain}, 16, 16, 1);
  cv::meanStdDev(plain, mean, stddev);
  EXPECT_EQ(stddev[0], 0.0);
}

}  // namespace
}  // namespace doaslam::sim
