// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/local_map.hpp"

#include <gtest/gtest.h>

namespace doaslam::vo {
namespace {

struct Keypoint {
  double u_px;
  double depth_m;  // 0: no depth
  bool in_mask;
};

Keyframe KeyframeOf(int id, const std::vector<Keypoint>& keypoints) {
  Keyframe kf;
  kf.id = id;
  for (const Keypoint& k : keypoints) {
    const Eigen::Vector2d uv(k.u_px, 200.0);
    kf.frame.keypoints.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()), 31.f);
    kf.frame.uv.push_back(uv);
    kf.frame.depth_m.push_back(k.depth_m);
    kf.frame.u_right.push_back(k.depth_m > 0.0 ? uv.x() - 40.0 / k.depth_m : -1.0);
    kf.frame.descriptors.push_back({});
    kf.frame.octave.push_back(0);
    kf.frame.in_mask.push_back(k.in_mask);
  }
  kf.point_of_kp.assign(keypoints.size(), -1);
  return kf;
}

// a keyframe makes points from its keypoints with depth, but not from those in the exclusion mask
// (ALGORITHMS.md §6.5, §6.7)
TEST(LocalMap, KeypointsInTheMaskMakeNoPoints) {
  const PinholeCamera cam;
  LocalMap map(5);
  map.AddKeyframe(KeyframeOf(0, {{100.0, 2.0, false}, {200.0, 2.0, true}, {300.0, 2.0, false}}),
                  cam, {1.0, 1.2}, 10.0, 0);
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

// the first keyframe makes a point of every keypoint with depth outside the mask (ORB-SLAM2
// StereoInitialization); a later one of its close keypoints, or of the nearest min_new_points + 1
// when the rest are far (ORB-SLAM2 CreateNewKeyFrame; ALGORITHMS.md §6.3, §6.5)
TEST(LocalMap, OnlyTheFirstKeyframeMakesAPointOfEveryKeypointWithDepth) {
  const PinholeCamera cam;
  const double close_depth_m = 3.0;
  const int min_new_points = 2;
  // five far keypoints (4-8 m, listed far first), one close, one in the mask, one without depth
  const std::vector<Keypoint> keypoints = {{100.0, 8.0, false}, {150.0, 7.0, false},
                                           {200.0, 6.0, false}, {250.0, 5.0, false},
                                           {300.0, 4.0, false}, {350.0, 1.5, false},
                                           {400.0, 2.0, true},  {450.0, 0.0, false}};
  LocalMap map(5);
  map.AddKeyframe(KeyframeOf(0, keypoints), cam, {1.0}, close_depth_m, min_new_points);
  const std::vector<int>& first = map.Keyframes().back().point_of_kp;
  for (std::size_t i = 0; i < 6; ++i) EXPECT_GE(first[i], 0) << "keypoint " << i;
  EXPECT_EQ(first[6], -1);
  EXPECT_EQ(first[7], -1);
  ASSERT_EQ(map.Points().size(), 6u);

  // the same keypoints, none tracked: the close one, then the two nearest far ones, and the
  // first far one beyond min_new_points ends the run (n_points > min_new_points)
  Keyframe second = KeyframeOf(1, keypoints);
  second.cam_from_world.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  map.AddKeyframe(std::move(second), cam, {1.0}, close_depth_m, min_new_points);
  const std::vector<int>& later = map.Keyframes().back().point_of_kp;
  EXPECT_EQ(map.Points().size(), 6u + 3u);
  EXPECT_GE(later[5], 0);  // 1.5 m: close
  EXPECT_GE(later[4], 0);  // 4 m
  EXPECT_GE(later[3], 0);  // 5 m: n_points = 3 > 2, stop
  EXPECT_EQ(later[2], -1);
  EXPECT_EQ(later[1], -1);
  EXPECT_EQ(later[0], -1);
  EXPECT_EQ(later[6], -1);
  EXPECT_EQ(later[7], -1);
}

}  // namespace
}  // namespace doaslam::vo
