// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/cgmm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

// 12 candidates, 30 feature slots with template phases 2 pi (i+1)(s+1) / 37 (modulus 0.5).
struct Templates {
  Eigen::MatrixXf re = Eigen::MatrixXf(12, 30), im = Eigen::MatrixXf(12, 30);
  Templates() {
    for (int i = 0; i < 12; ++i) {
      for (int s = 0; s < 30; ++s) {
        const double phase = 2.0 * 3.14159265358979 * (i + 1) * (s + 1) / 37.0;
        re(i, s) = static_cast<float>(0.5 * std::cos(phase));
        im(i, s) = static_cast<float>(0.5 * std::sin(phase));
      }
    }
  }
  // features equal to the templates of candidate i on every slot
  DprtfFeatures Of(int i) const {
    DprtfFeatures f;
    for (int s = 0; s < 30; ++s) {
      f.value.emplace_back(re(i, s), im(i, s));
      f.slot.push_back(s);
    }
    return f;
  }
};

class CgmmUpdateTest : public ::testing::TestWithParam<CgmmUpdate> {};

// Repeated observations of one candidate concentrate the weights there; Decay() relaxes them
// towards uniform; the weights always sum to one.
TEST_P(CgmmUpdateTest, ConcentratesOnObservedCandidateAndDecays) {
  const Templates t;
  Cgmm cgmm(t.re, t.im, {.update = GetParam()});
  EXPECT_NEAR(cgmm.Weights()[3], 1.0 / 12.0, 1e-12);
  const DprtfFeatures f = t.Of(7);
  for (int k = 0; k < 60; ++k) cgmm.Update(f);
  Eigen::Index best = 0;
  cgmm.Weights().maxCoeff(&best);
  EXPECT_EQ(best, 7);
  EXPECT_GT(cgmm.Weights()[7], 0.5);
  EXPECT_NEAR(cgmm.Weights().sum(), 1.0, 1e-9);
  for (int k = 0; k < 200; ++k) cgmm.Decay();
  EXPECT_NEAR(cgmm.Weights().maxCoeff(), 1.0 / 12.0, 1e-4);
  EXPECT_NEAR(cgmm.Weights().sum(), 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(EveryRule, CgmmUpdateTest,
                         ::testing::Values(CgmmUpdate::kExponentiatedGradient,
                                           CgmmUpdate::kRecursiveEm, CgmmUpdate::kBinRecursiveEm),
                         [](const ::testing::TestParamInfo<CgmmUpdate>& info) {
                           std::string name = ToString(info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Two sources sharing a frame, each holding whole bins (3 slots per bin): bins 0-6 carry candidate
// 2, bins 7-9 candidate 9, so the bins' mean posterior p is 0.7 and 0.3. The bin-level recursive
// EM with fixed share, w <- (1 - alpha)((1 - rho) w + rho p) + alpha / I, settles on
// w = ((1 - alpha) rho p + alpha / I) / (1 - (1 - alpha)(1 - rho)).
TEST(Cgmm, BinRecursiveEmWeighsEachSourceByItsShareOfBins) {
  const Templates t;
  DprtfFeatures mixed;
  const DprtfFeatures a = t.Of(2), b = t.Of(9);
  for (std::size_t s = 0; s < 30; ++s) {
    mixed.value.push_back(s < 21 ? a.value[s] : b.value[s]);
    mixed.slot.push_back(static_cast<int>(s));
  }
  const CgmmOptions options{.update = CgmmUpdate::kBinRecursiveEm};
  Cgmm cgmm(t.re, t.im, options, 3);
  for (int k = 0; k < 200; ++k) cgmm.Update(mixed);
  const double alpha = options.share, rho = options.em_step;
  const auto settled = [&](double p) {
    return ((1.0 - alpha) * rho * p + alpha / 12.0) / (1.0 - (1.0 - alpha) * (1.0 - rho));
  };
  EXPECT_NEAR(cgmm.Weights()[2], settled(0.7), 2e-3);
  EXPECT_NEAR(cgmm.Weights()[9], settled(0.3), 2e-3);
  EXPECT_NEAR(cgmm.Weights()[5], settled(0.0), 2e-3);
  EXPECT_NEAR(cgmm.Weights().sum(), 1.0, 1e-9);
  // one bin of candidate 9 alone moves the weights a step rho towards it
  Cgmm fresh(t.re, t.im, {.update = CgmmUpdate::kBinRecursiveEm, .share = 0.0}, 3);
  DprtfFeatures one_bin;
  one_bin.value.assign(b.value.begin() + 27, b.value.end());
  one_bin.slot = {27, 28, 29};
  fresh.Update(one_bin);
  EXPECT_NEAR(fresh.Weights()[9], (1.0 - rho) / 12.0 + rho, 2e-3);
}

// A feature with |c| > 0.5 is folded to 1 - |c| with the same phase (ALGORITHMS.md §3.2), so
// c = 0.8 e^{j phi} scores like 0.2 e^{j phi}.
// Fixed share keeps every weight at alpha / I or more, so that after a long run on one candidate
// the weights move to a newly observed one sooner than without it.
TEST(Cgmm, FixedShareKeepsAFloorAndFollowsASwitchSooner) {
  const Templates t;
  const auto frames_to_switch = [&](double share) {
    Cgmm cgmm(t.re, t.im, {.share = share});
    for (int k = 0; k < 300; ++k) cgmm.Update(t.Of(2));
    if (share > 0) {
      EXPECT_GE(cgmm.Weights().minCoeff(), share / 12.0 - 1e-15);
    } else {
      EXPECT_LT(cgmm.Weights().minCoeff(), 1e-6);  // the entropy term's sparsity
    }
    for (int k = 1; k <= 300; ++k) {
      cgmm.Update(t.Of(9));
      Eigen::Index best = 0;
      cgmm.Weights().maxCoeff(&best);
      if (best == 9) return k;
    }
    return 301;
  };
  const int with_share = frames_to_switch(0.01);
  const int without = frames_to_switch(0.0);
  std::printf("frames to follow the switch: %d with share 0.01, %d without\n", with_share, without);
  EXPECT_LT(with_share, without);
  EXPECT_LE(with_share, 10);
}

TEST(Cgmm, FoldsFeaturesAboveOneHalf) {
  const Templates t;
  Cgmm loud(t.re, t.im, {}), quiet(t.re, t.im, {});
  DprtfFeatures a = t.Of(4), b = t.Of(4);
  for (std::size_t n = 0; n < a.value.size(); ++n) {
    a.value[n] *= 1.6f;  // modulus 0.8
    b.value[n] *= 0.4f;  // modulus 0.2
  }
  loud.Update(a);
  quiet.Update(b);
  EXPECT_TRUE(loud.Weights().isApprox(quiet.Weights(), 1e-5));
}

// With the smallest variance taken, 1e-6, features 0.0098 from their template have likelihoods
// exp(-96) = 2e-42, below the smallest normal float: their mixture's inverse would overflow to inf
// and turn every weight into NaN. They count as vanished instead, for every rule.
TEST_P(CgmmUpdateTest, LikelihoodsBelowTheFloatRangeVanishInsteadOfOverflowing) {
  const Templates t;
  Cgmm cgmm(t.re, t.im, {.variance = 1e-6, .update = GetParam()});
  DprtfFeatures f = t.Of(7);
  for (auto& c : f.value) c *= 1.0f - 0.0196f;  // modulus 0.49: 0.0098 from the template
  for (int k = 0; k < 5; ++k) cgmm.Update(f);
  EXPECT_TRUE(cgmm.Weights().allFinite()) << cgmm.Weights().transpose();
  EXPECT_NEAR(cgmm.Weights().sum(), 1.0, 1e-9);
  EXPECT_GE(cgmm.Weights().minCoeff(), 0.0);
}

TEST(Cgmm, ParseAndBadOptions) {
  EXPECT_EQ(ParseCgmmUpdate(ToString(CgmmUpdate::kRecursiveEm)), CgmmUpdate::kRecursiveEm);
  EXPECT_EQ(ParseCgmmUpdate("bin-em"), CgmmUpdate::kBinRecursiveEm);
  EXPECT_EQ(ParseCgmmUpdate("eg"), CgmmUpdate::kExponentiatedGradient);
  ExpectErrorContaining<InputError>([] { ParseCgmmUpdate("vem"); },
                                    {"unknown CGMM update 'vem'", "(known: eg, recursive-em, bin-em)"});
  ExpectErrorContaining<ConfigError>(
      [] { CgmmOptions{.variance = -0.1}.Validate(); },
      {"CgmmOptions::variance = -0.1", "violated: 1e-06 <= variance <= 1e+06"});
  ExpectErrorContaining<ConfigError>([] { CgmmOptions{.variance = 1e-7}.Validate(); },
                                     {"CgmmOptions::variance = 1e-07"});
  ExpectErrorContaining<ConfigError>(
      [] { CgmmOptions{.max_gain = std::numeric_limits<double>::infinity()}.Validate(); },
      {"CgmmOptions::max_gain = inf", "violated: max_gain > 1 && max_gain <= 1e6"});
}

}  // namespace
}  // namespace doaslam
