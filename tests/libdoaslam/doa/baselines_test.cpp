// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// SRP-PHAT, GCC-PHAT + least squares, MUSIC and NormMUSIC through the shared DoaLocalizer
// interface, grid and peak picker: a single free-field source is found within 5 deg.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "doaslam/doa/make_localizer.hpp"
#include "doaslam/error.hpp"
#include "support/doa_scoring.hpp"
#include "support/expect_error.hpp"
#include "support/free_field_synth.hpp"

namespace doaslam {
namespace {

using doaslam::testing::ExpectErrorContaining;

constexpr double kFs = 16000.0;

class BaselineTest : public ::testing::TestWithParam<DoaMethod> {};

TEST_P(BaselineTest, LocatesSingleSourceWithin5Degrees) {
  for (double az_deg : {30.0, -115.0, 172.5}) {
    const auto n = static_cast<Eigen::Index>(2.0 * kFs);
    const Eigen::VectorXf s = test::SteadyNoise(n, kFs, 0.2, 21);
    const double az = test::Deg(az_deg);
    const Eigen::MatrixXf x = test::SynthesizeFreeField(
        AzureKinectArray(), {{[az](double) { return az; }, s}}, kFs, 20.0, 4);
    DoaOptions options;
    options.method = GetParam();
    auto localizer = MakeDoaLocalizer(AzureKinectArray(), options);
    EXPECT_EQ(localizer->Method(), GetParam());
    const std::vector<test::ScoredSource> truth{
        {[az](double) { return az; }, [](double) { return true; }}};
    const auto score = test::ScoreDoa(localizer->Process(x), truth, 0.5, 5.0);
    EXPECT_GE(score.DetectionRate(), 0.98) << ToString(GetParam()) << " at " << az_deg << " deg";
    EXPECT_LE(score.MeanError_deg(), 2.6) << ToString(GetParam()) << " at " << az_deg << " deg";
  }
}

INSTANTIATE_TEST_SUITE_P(AllBaselines, BaselineTest,
                         ::testing::Values(DoaMethod::kSrpPhat, DoaMethod::kGccPhat,
                                           DoaMethod::kMusic, DoaMethod::kNormMusic),
                         [](const auto& info) {
                           std::string name = ToString(info.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(DoaMethod, ParseRoundTripAndUnknownName) {
  for (DoaMethod m : {DoaMethod::kDprtf, DoaMethod::kSrpPhat, DoaMethod::kGccPhat,
                      DoaMethod::kMusic, DoaMethod::kNormMusic}) {
    EXPECT_EQ(ParseDoaMethod(ToString(m)), m);
  }
  ExpectErrorContaining<InputError>(
      [] { ParseDoaMethod("beamformer"); },
      {"unknown DOA method 'beamformer'", "(known: dprtf, srp-phat, gcc-phat, music, normmusic)"});
}

TEST(MakeDoaLocalizer, RejectsBadOptionsAndGeometry) {
  DoaOptions options;
  options.music.num_sources = 7;
  options.method = DoaMethod::kMusic;
  ExpectErrorContaining<ConfigError>(
      [&] { MakeDoaLocalizer(AzureKinectArray(), options); },
      {"MusicOptions::num_sources = 7", "violated: num_sources < number of microphones (7)"});
  options = {};
  options.cgmm.variance = -0.1;
  ExpectErrorContaining<ConfigError>(
      [&] { MakeDoaLocalizer(AzureKinectArray(), options); },
      {"CgmmOptions::variance = -0.1", "violated: 1e-06 <= variance <= 1e+06"});
  const ArrayGeometry one{.name = "mono", .mic_positions_m = Eigen::Matrix3Xd::Zero(3, 1)};
  ExpectErrorContaining<ConfigError>([&] { MakeDoaLocalizer(one, DoaOptions{}); },
                                     {"ArrayGeometry 'mono' has 1 microphone(s)", "at least 2 are needed"});
}

}  // namespace
}  // namespace doaslam
