// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/local_map.hpp"

#include <gtest/gtest.h>

namespace doaslam::vo {
namespace {

// a keyframe makes points from its keypoints with depth, but not from those in the exclusion mask
// (ALGORITHMS.md §6.5, §6.7)
TEST(LocalMap, KeypointsInTheMaskMakeNoPoints) {
  const PinholeCamera cam;
  Keyframe kf;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d uv(100.0 + 100.0 * i, 200.0);
    kf.frame.keypoints.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()), 31.f);
    kf.frame.uv.push_back(uv);
    kf.frame.depth_m.push_back(2.0);
    kf.frame.u_right.push_back(uv.x() - 40.0 / 2.0);
    kf.frame.descriptors.push_back({});
    kf.frame.octave.push_back(0);
    kf.frame.in_mask.push_back(i == 1);
  }
  LocalMap map(5);
  map.AddKeyframe(kf, cam, {1.0, 1.2}, 10.0, 0);
  const Keyframe& added = map.Keyframes().back();
  ASSERT_EQ(map.Points().size(), 2u);
  EXPECT_GE(added.point_of_kp[0], 0);
  EXPECT_EQ(added.point_of_kp[1], -1);
  EXPECT_GE(added.point_of_kp[2], 0);
  // the point of keypoint 2 is its pixel unprojected at its depth (camera = world here)
  const Eigen::Vector3d p = map.Points()[static_cast<std::size_t>(added.point_of_kp[2])].p_in_world;
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
  EXPECT_NEAR(cam.Project(p).x(), 300.0, 1e-9);
}

}  // namespace
}  // namespace doaslam::vo
