// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/mask_metrics.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::eval {
namespace {

using doaslam::testing::ExpectErrorContaining;

TEST(MaskScores, CountsAgainstChosenObjects) {
  cv::Mat ids(10, 20, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(0, 0, 5, 10)).setTo(1);   // sounding robot: 50 px
  ids(cv::Rect(15, 0, 5, 10)).setTo(2);  // silent robot: 50 px
  cv::Mat zone(10, 20, CV_8UC1, cv::Scalar(0));
  zone(cv::Rect(2, 0, 8, 10)).setTo(255);  // columns 2..9: 80 px, 30 of them on robot 1
  MaskScores s;
  s.Add(zone, ids, {1});
  EXPECT_EQ(s.predicted_px, 80u);
  EXPECT_EQ(s.truth_px, 50u);
  EXPECT_EQ(s.intersection_px, 30u);
  EXPECT_EQ(s.union_px, 100u);
  EXPECT_DOUBLE_EQ(s.Precision().value(), 30.0 / 80.0);
  EXPECT_DOUBLE_EQ(s.Recall().value(), 0.6);
  EXPECT_DOUBLE_EQ(s.Iou().value(), 0.3);
  s.Add(zone, ids, {1});  // sums over frames
  EXPECT_DOUBLE_EQ(s.Iou().value(), 0.3);
  EXPECT_EQ(s.truth_px, 100u);

  // two sounding robots; the background (0) and ids no instance mask can hold are never truth;
  // any non-zero predicted value counts
  MaskScores both;
  cv::Mat faint = zone / 255;
  both.Add(faint, ids, {-1, 0, 1, 2, 70000});
  EXPECT_EQ(both.predicted_px, 80u);
  EXPECT_EQ(both.truth_px, 100u);
  EXPECT_EQ(both.intersection_px, 30u);
  EXPECT_EQ(both.union_px, 150u);

  MaskScores empty;
  empty.Add(cv::Mat(10, 20, CV_8UC1, cv::Scalar(0)), ids, {7});
  EXPECT_FALSE(empty.Precision().has_value());  // nothing predicted
  EXPECT_FALSE(empty.Recall().has_value());     // no target pixel
  EXPECT_FALSE(empty.Iou().has_value());        // neither
  ExpectErrorContaining<InputError>([&] { empty.Add(cv::Mat(5, 5, CV_8UC1), ids, {1}); },
                                    {"predicted mask is 5x5 but the instance mask is 20x10"});
}

TEST(CountOnMovingObjects, IgnoresPointsOutsideTheImage) {
  cv::Mat ids(10, 20, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(0, 0, 5, 10)).setTo(3);
  const auto [on, counted] = CountOnMovingObjects({{1.2f, 3.0f}, {10.0f, 3.0f}, {-4.0f, 1.0f}}, ids);
  EXPECT_EQ(on, 1u);
  EXPECT_EQ(counted, 2u);
}

TEST(StaticObjectIds, ObjectsThatNeverLeaveTheirFirstPose) {
  const auto at = [](double t_s, double x_m, double yaw_deg) {
    StampedPose p{.t_s = t_s};
    p.world_from_body.translate(Eigen::Vector3d(x_m, 2.0, 0.18));
    p.world_from_body.rotate(Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    return p;
  };
  const std::map<int, Trajectory> objects{
      {1, {at(0, 1.0, 30), at(1, 1.005, 30.5), at(2, 1.0, 30)}},  // 5 mm, 0.5 deg: parked
      {2, {at(0, 1.0, 30), at(1, 1.02, 30)}},                     // 2 cm: moves
      {3, {at(0, 1.0, 30), at(1, 1.0, 31.5)}},                    // turns 1.5 deg on the spot
      {4, {at(0, 3.0, 0)}},                                        // a single pose
      {5, {}}};                                                    // unknown: may move
  EXPECT_EQ(StaticObjectIds(objects), (std::set<int>{1, 4}));
  EXPECT_EQ(StaticObjectIds(objects, 0.001, 0.1), (std::set<int>{4}));
  EXPECT_EQ(StaticObjectIds(objects, 0.03, 2.0), (std::set<int>{1, 2, 3, 4}));
}

TEST(WithoutObjects, ClearsTheGivenInstances) {
  cv::Mat ids(4, 6, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(0, 0, 2, 4)).setTo(3);
  ids(cv::Rect(4, 0, 2, 4)).setTo(300);
  const cv::Mat moving = WithoutObjects(ids, {300, 7, 0, 70000});
  EXPECT_EQ(cv::countNonZero(moving == 3), 8);
  EXPECT_EQ(cv::countNonZero(moving), 8);
  EXPECT_EQ(cv::countNonZero(ids == 300), 8) << "the input is left as it was";
  ExpectErrorContaining<InputError>(
      [] { WithoutObjects(cv::Mat(4, 6, CV_8UC1, cv::Scalar(0)), {1}); },
      {"instance mask must be 16-bit"});
}

}  // namespace
}  // namespace doaslam::eval
