// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/shoebox_room.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;

// Sabine inversion (ALGORITHMS.md §7.1): β = 0.7851 at T60 = 0.3 s and 0.8990 at 0.6 s in a
// 6×5×3 m room.
TEST(ShoeboxRoom, SabineInversionMatchesSpecFigures) {
  const Eigen::Vector3d size(6.0, 5.0, 3.0);
  EXPECT_NEAR(SabineBetaFromT60(size, 0.3, 343.0)[0], 0.7851, 1e-4);
  EXPECT_NEAR(SabineBetaFromT60(size, 0.6, 343.0)[5], 0.8990, 1e-4);
}

// Sabine(SabineBetaFromT60(T)) = T, and Eyring is shorter than Sabine.
TEST(ShoeboxRoom, SabineRoundTripAndEyringShorter) {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.4, room.c_mps);
  EXPECT_NEAR(SabineT60_s(room), 0.4, 1e-12);
  EXPECT_LT(EyringT60_s(room), SabineT60_s(room));
  EXPECT_GT(EyringT60_s(room), 0.8 * SabineT60_s(room));
}

// Habets' default length: Sabine T60 · fs, clamped to 0.128 s.
TEST(ShoeboxRoom, DefaultRirSamples) {
  ShoeboxRoom room{.size_m = {6.0, 5.0, 3.0}};
  room.beta = SabineBetaFromT60(room.size_m, 0.5, room.c_mps);
  EXPECT_NEAR(DefaultRirSamples(room, 16000.0), 8000, 1);
  room.beta.fill(0.0);
  EXPECT_EQ(DefaultRirSamples(room, 16000.0), static_cast<int>(0.128 * 16000.0));
}

TEST(ShoeboxRoom, ImpossibleT60NamesParameterAndValue) {
  const Eigen::Vector3d size(6.0, 5.0, 3.0);
  ExpectErrorContaining<InputError>([&] { SabineBetaFromT60(size, 0.05, 343.0); },
                                    {"t60_s = 0.05", "needs absorption", "> 1"});
  ExpectErrorContaining<InputError>([&] { SabineBetaFromT60(size, -1.0, 343.0); },
                                    {"t60_s = -1", "violated: finite and > 0 s"});
  ExpectErrorContaining<InputError>(
      [&] { SabineBetaFromT60(size, std::numeric_limits<double>::quiet_NaN(), 343.0); },
      {"t60_s = nan", "violated: finite and > 0 s"});
}

TEST(ShoeboxRoom, ValidateNamesField) {
  ShoeboxRoom room;
  room.beta[3] = 1.0;
  ExpectErrorContaining<ConfigError>([&] { room.Validate(); },
                                     {"beta[3] (wall y=Ly) = 1", "violated: 0 <= beta < 1"});
  room = ShoeboxRoom{};
  room.size_m.y() = std::numeric_limits<double>::quiet_NaN();
  ExpectErrorContaining<ConfigError>(
      [&] { room.Validate(); },
      {"ShoeboxRoom::size_m = (6, nan, 3)", "violated: every side > 0 and <= 1000 m"});
  room = ShoeboxRoom{.c_mps = 0.0};
  ExpectErrorContaining<ConfigError>(
      [&] { room.Validate(); },
      {"ShoeboxRoom::c_mps = 0", "violated: 100 <= c_mps <= 2000"});
}

TEST(ShoeboxRoom, OutsidePointNamesWhat) {
  const ShoeboxRoom room;
  EXPECT_NO_THROW(CheckInsideRoom(room, {1.0, 1.0, 1.0}, "source"));
  ExpectErrorContaining<InputError>(
      [&] { CheckInsideRoom(room, {6.5, 1.0, 1.0}, "microphone 2"); },
      {"microphone 2 = (6.5, 1, 1)", "not strictly inside the room (6, 5, 3) m"});
  // a point on a wall is outside too: the check is strict
  ExpectErrorContaining<InputError>(
      [&] { CheckInsideRoom(room, {0.0, 1.0, 1.0}, "source"); },
      {"source = (0, 1, 1)", "not strictly inside the room (6, 5, 3) m"});
}

}  // namespace
}  // namespace doaslam::sim
