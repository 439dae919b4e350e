// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Which sources doa_groundtruth.txt says are heard at a given time.
#include "doaslam/dataset/doa_groundtruth.hpp"

#include <gtest/gtest.h>

namespace doaslam::dataset {
namespace {

// frames every 8 ms: sources 1 and 2 at 0.008 s, source 2 alone at 0.016 s,
// nothing at 0.024 s (no line), source 3 at 0.032 s
const std::vector<DoaLabel> kLabels = {{.t_s = 0.008, .source_id = 1},
                                       {.t_s = 0.008, .source_id = 2},
                                       {.t_s = 0.016, .source_id = 2},
                                       {.t_s = 0.032, .source_id = 3}};

TEST(ActiveSourcesAt, AreTheSourcesOfTheNearestFrame) {
  using Ids = std::set<int>;
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.008, 0.005), (Ids{1, 2}));
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.0115, 0.005),
            (Ids{1, 2})); // nearer 0.008 than 0.016
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.0125, 0.005), (Ids{2}));
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.030, 0.005), (Ids{3}));
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.004, 0.005),
            (Ids{1, 2})); // before the first frame
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.036, 0.005),
            (Ids{3})); // after the last one
}

TEST(ActiveSourcesAt, IsEmptyFartherThanTheGapFromAnyFrame) {
  EXPECT_TRUE(ActiveSourcesAt(kLabels, 0.024, 0.005)
                  .empty()); // the frame without a line
  EXPECT_TRUE(ActiveSourcesAt(kLabels, 1.0, 0.005).empty());
  EXPECT_TRUE(ActiveSourcesAt({}, 0.008, 0.005).empty());
  EXPECT_EQ(ActiveSourcesAt(kLabels, 0.023, 0.0075),
            (std::set<int>{2})); // 7 ms from 0.016 s
}

} // namespace
} // namespace doaslam::dataset
