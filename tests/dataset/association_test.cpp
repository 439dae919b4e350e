// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/association.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/reference_association.hpp"

namespace doaslam::dataset {
namespace {

using doaslam::testing::ExpectErrorContaining;
using doaslam::testing::ReferenceAssociate;

TEST(AssociateTimestamps, GreedyByDifferenceOneToOne) {
  // both colour stamps are within the window of depth 1.008; the closer one (1.012) takes it and
  // 1.00 stays unpaired; 1.10 pairs with 1.115
  const std::vector<double> rgb{1.00, 1.012, 1.10};
  const std::vector<double> depth{1.008, 1.115};
  const auto pairs = AssociateTimestamps(rgb, depth);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], (IndexPair{1, 0}));
  EXPECT_EQ(pairs[1], (IndexPair{2, 1}));
}

TEST(AssociateTimestamps, WindowIsStrictAndOffsetApplies) {
  // exactly representable stamps: |d| = 0.25 is not < 0.25
  EXPECT_TRUE(AssociateTimestamps({0.5}, {0.25}, {.max_difference_s = 0.25}).empty());
  EXPECT_EQ(AssociateTimestamps({0.5}, {0.25}, {.max_difference_s = 0.2500001}).size(), 1u);
  const std::vector<double> a{10.0};
  EXPECT_EQ(AssociateTimestamps(a, {10.0199}).size(), 1u);
  EXPECT_EQ(AssociateTimestamps(a, {9.5}, {.max_difference_s = 0.02, .offset_s = 0.5}).size(), 1u);
}

TEST(AssociateTimestamps, MatchesLiteralReferenceOnRandomStreams) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.012, 0.012);
  std::bernoulli_distribution drop(0.1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> a, b;
    for (int k = 0; k < 300; ++k) {
      if (!drop(rng)) a.push_back(k / 30.0 + jitter(rng) * 0.1);
      if (!drop(rng)) b.push_back(k / 30.0 + jitter(rng));
    }
    std::sort(b.begin(), b.end());
    const double offset = trial % 2 ? 0.003 : 0.0;
    EXPECT_EQ(AssociateTimestamps(a, b, {.max_difference_s = 0.02, .offset_s = offset}),
              ReferenceAssociate(a, b, 0.02, offset));
  }
}

TEST(AssociateTimestamps, RejectsNonPositiveWindow) {
  ExpectErrorContaining<ConfigError>(
      [] { AssociateTimestamps({1.0}, {1.0}, {.max_difference_s = 0.0}); },
      {"AssociationOptions::max_difference_s = 0",
       "violated: std::isfinite(max_difference_s) && max_difference_s > 0"});
}

}  // namespace
}  // namespace doaslam::dataset
