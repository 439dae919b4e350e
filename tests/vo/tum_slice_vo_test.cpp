// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The VO on the real TUM fr1/xyz slice with the freiburg1 calibration (distorted camera).
#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "doaslam/dataset/sequence.hpp"
#include "doaslam/eval/trajectory_error.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"
#include "support/tum_slice.hpp"

namespace doaslam::vo {
namespace {

using doaslam::testing::kTumSlice;

struct SliceRun {
  Trajectory trajectory;
  std::vector<FrameResult> results;
};

SliceRun RunSlice() {
  cv::setNumThreads(1);
  const auto seq = dataset::Sequence::Open(kTumSlice);
  RgbdOdometry vo(seq.GetCalibration().camera);
  SliceRun run;
  for (std::size_t i = 0; i < seq.Frames().size(); ++i) {
    const FrameResult r = vo.Track(seq.LoadRgb(i), seq.LoadDepth_m(i), seq.Frames()[i].rgb_t_s);
    run.trajectory.push_back({r.t_s, r.world_from_cam});
    run.results.push_back(r);
  }
  return run;
}

TEST(TumSliceVo, AteBelowOnePointFiveCentimetresAndNoLostFrame) {
  ASSERT_TRUE(std::filesystem::is_directory(kTumSlice)) << "run the tests from the repository root";
  const auto seq = dataset::Sequence::Open(kTumSlice);
  ASSERT_TRUE(seq.GetCalibration().camera.HasDistortion());
  const SliceRun run = RunSlice();
  ASSERT_EQ(run.trajectory.size(), seq.Frames().size());
  int lost = 0;
  for (const auto& r : run.results) lost += r.state == TrackingState::kLost ? 1 : 0;
  EXPECT_EQ(lost, 0);
  const eval::AteResult ate = eval::ComputeAte(*seq.GroundTruth(), run.trajectory);
  RecordProperty("ate_rmse_m", std::to_string(ate.translation_m.rmse));
  std::printf("TUM fr1/xyz slice: ATE RMSE %.4f m over %zu frames\n", ate.translation_m.rmse,
              run.trajectory.size());
  EXPECT_LE(ate.translation_m.rmse, 0.015);
}

}  // namespace
}  // namespace doaslam::vo
