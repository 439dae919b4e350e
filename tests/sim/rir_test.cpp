// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/rir.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/error.hpp"
#include "sim/gcc_phat.hpp"
#include "sim/reference_rir.hpp"
#include "sim/test_signals.hpp"
#include "support/expect_error.hpp"

namespace doaslam::sim {
namespace {

using doaslam::testing::ExpectErrorContaining;
using testing::ReferenceRir;
using testing::SchroederT60_s;
using testing::RelativeL2;

ShoeboxRoom SmallRoom() {
  ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
  room.beta = SabineBetaFromT60(room.size_m, 0.15, room.c_mps);
  return room;
}

Eigen::Matrix3Xd TwoMics() {
  Eigen::Matrix3Xd mics(3, 2);
  mics << 2.5, 2.54, 1.8, 1.8, 1.2, 1.25;
  return mics;
}

// Band-limited (sinc) reconstruction of h around its largest tap; returns the peak position.
double SincPeak(const Eigen::RowVectorXf& h) {
  Eigen::Index k = 0;
  h.maxCoeff(&k);
  auto value = [&](double t) {
    double v = 0.0;
    for (Eigen::Index n = 0; n < h.size(); ++n) {
      const double x = std::numbers::pi * (t - static_cast<double>(n));
      v += h(n) * (std::abs(x) < 1e-12 ? 1.0 : std::sin(x) / x);
    }
    return v;
  };
  return testing::GoldenSectionMax(value, static_cast<double>(k) - 1.0,
                                   static_cast<double>(k) + 1.0, 60);
}


// Image-energy prediction: histogram of (A/(4πd))² at the arrival sample.
Eigen::VectorXd ImageEnergy(const ShoeboxRoom& room, const Eigen::Vector3d& src,
                            const Eigen::Vector3d& mic, double fs_hz, int N) {
  const double cTs = room.c_mps / fs_hz;
  const Eigen::Vector3d s = src / cTs, r = mic / cTs, L = room.size_m / cTs;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(N);
  const auto& b = room.beta;
  Eigen::Vector3i n;
  for (int a = 0; a < 3; ++a) n[a] = static_cast<int>(std::ceil(N / (2.0 * L[a])));
  for (int mx = -n[0]; mx <= n[0]; ++mx)
    for (int my = -n[1]; my <= n[1]; ++my)
      for (int mz = -n[2]; mz <= n[2]; ++mz)
        for (int q = 0; q < 8; ++q) {
          const int qx = q & 1, qy = (q >> 1) & 1, qz = (q >> 2) & 1;
          const Eigen::Vector3d R((1 - 2 * qx) * s.x() - r.x() + 2 * mx * L.x(),
                                  (1 - 2 * qy) * s.y() - r.y() + 2 * my * L.y(),
                                  (1 - 2 * qz) * s.z() - r.z() + 2 * mz * L.z());
          const double d = R.norm();
          if (d >= N) continue;
          const double A = std::pow(b[0], std::abs(mx - qx)) * std::pow(b[1], std::abs(mx)) *
                           std::pow(b[2], std::abs(my - qy)) * std::pow(b[3], std::abs(my)) *
                           std::pow(b[4], std::abs(mz - qz)) * std::pow(b[5], std::abs(mz));
          const double g = A / (4.0 * std::numbers::pi * d * cTs);
          e(static_cast<Eigen::Index>(d)) += g * g;
        }
  return e;
}

struct FastCase {
  std::string name;
  RirOptions options;
  std::array<double, 6> beta;  // all zero = SmallRoom()'s Sabine β
};

void PrintTo(const FastCase& c, std::ostream* os) {
  *os << c.name;
}

class FastVsReference : public ::testing::TestWithParam<FastCase> {};

// The table/threaded loop equals the plain Habets loop within 1e-4 relative L2 (issue 3 item 2).
TEST_P(FastVsReference, Agree) {
  ShoeboxRoom room = SmallRoom();
  if (GetParam().beta[0] > 0.0) room.beta = GetParam().beta;
  const Eigen::Vector3d src(1.1, 0.9, 1.4);
  const Eigen::MatrixXf fast = ComputeRir(room, src, TwoMics(), GetParam().options);
  const Eigen::MatrixXd ref = ReferenceRir(room, src, TwoMics(), GetParam().options);
  ASSERT_EQ(fast.cols(), ref.cols());
  EXPECT_LT(RelativeL2(fast, ref), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    Rir, FastVsReference,
    ::testing::Values(
        FastCase{"omni", {.fs_hz = 8000.0}, {}},
        FastCase{
            "omni_16k_two_threads", {.fs_hz = 16000.0, .num_samples = 1600, .num_threads = 2}, {}},
        FastCase{"cardioid_oriented",
                 {.fs_hz = 8000.0,
                  .mic_type = MicType::kCardioid,
                  .mic_azimuth_rad = 0.7,
                  .mic_elevation_rad = -0.3},
                 {}},
        FastCase{"hypercardioid", {.fs_hz = 8000.0, .mic_type = MicType::kHypercardioid}, {}},
        FastCase{"subcardioid", {.fs_hz = 8000.0, .mic_type = MicType::kSubcardioid}, {}},
        FastCase{"bidirectional", {.fs_hz = 8000.0, .mic_type = MicType::kBidirectional}, {}},
        FastCase{"order_window", {.fs_hz = 8000.0, .max_order = 3, .min_order = 1}, {}},
        FastCase{"no_highpass", {.fs_hz = 8000.0, .highpass = false}, {}},
        FastCase{"asymmetric_beta",
                 {.fs_hz = 8000.0, .num_samples = 1200},
                 {0.95, 0.3, 0.8, 0.0, 0.6, 0.9}}),
    [](const auto& info) { return info.param.name; });

// With β = 0 and the high-pass off: the arrival sits at r/c·fs (centroid and sinc peak within 0.01 sample).
TEST(Rir, AnechoicDirectPathDelay) {
  ShoeboxRoom room{.size_m = {6.0, 5.0, 3.0}};
  room.beta.fill(0.0);
  const Eigen::Vector3d src(1.234, 2.0, 1.5), mic(3.0, 3.1, 1.2);
  const double fs = 16000.0;
  const Eigen::RowVectorXf h = ComputeRir(room, src, mic, {.fs_hz = fs, .highpass = false}).row(0);
  const double expected = (mic - src).norm() / room.c_mps * fs;
  double num = 0.0;
  for (Eigen::Index n = 0; n < h.size(); ++n) num += static_cast<double>(n) * h(n);
  EXPECT_NEAR(num / h.cast<double>().sum(), expected, 0.01);
  EXPECT_NEAR(SincPeak(h), expected, 0.01);
}

// Taps sum to 1/(4πr) within 0.1 % and follow the 1/r law. Distances exceed half the 8 ms
// sinc (1.37 m) so that no tap falls before t = 0.
TEST(Rir, AnechoicTapsSumToInverse4PiR) {
  ShoeboxRoom room{.size_m = {6.0, 5.0, 3.0}};
  room.beta.fill(0.0);
  const Eigen::Vector3d src(1.0, 1.0, 1.5);
  for (double r : {1.5, 2.2, 3.0}) {
    const Eigen::Vector3d mic = src + Eigen::Vector3d(r, 0.6 * r, 0.0).normalized() * r;
    const Eigen::MatrixXf h = ComputeRir(room, src, mic, {.fs_hz = 16000.0, .highpass = false});
    EXPECT_NEAR(h.cast<double>().sum() * 4.0 * std::numbers::pi * r, 1.0, 1e-3) << "r = " << r;
  }
}

// Order 0 is the direct path alone; order 1 adds exactly the six first-order images, each
// contributing β_w/(4πd_w) to the tap sum (high-pass off, arrivals far from the RIR ends).
TEST(Rir, FirstOrderImagesCarryWallBeta) {
  ShoeboxRoom room{.size_m = {20.0, 18.0, 16.0}};
  room.beta = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4};
  const Eigen::Vector3d src(5.0, 6.0, 7.0), mic(9.0, 8.0, 9.0);
  const RirOptions options{.fs_hz = 8000.0, .num_samples = 2000, .max_order = 0, .highpass = false};
  const double d0 = (mic - src).norm();
  const double order0 = ComputeRir(room, src, mic, options).cast<double>().sum();
  EXPECT_NEAR(order0 * 4.0 * std::numbers::pi * d0, 1.0, 1e-3);

  RirOptions first = options;
  first.max_order = 1;
  double expected = 1.0 / (4.0 * std::numbers::pi * d0);
  for (int w = 0; w < 6; ++w) {
    // mirror the source in wall w: coordinate a → −s_a (w even) or 2L_a − s_a (w odd)
    Eigen::Vector3d image = src;
    const int a = w / 2;
    image[a] = (w % 2 == 0) ? -src[a] : 2.0 * room.size_m[a] - src[a];
    expected += room.beta[static_cast<std::size_t>(w)] / (4.0 * std::numbers::pi * (mic - image).norm());
  }
  EXPECT_NEAR(ComputeRir(room, src, mic, first).cast<double>().sum() / expected, 1.0, 1e-3);
}

// White noise from a far source through the anechoic RIRs of the Azure Kinect array; the
// interpolated GCC-PHAT lag of every pair equals (|r_i − s| − |r_j − s|)/c·fs within 0.05 sample.
TEST(Rir, TdoaAcrossTheArrayMatchesGeometry) {
  ShoeboxRoom room{.size_m = {20.0, 16.0, 8.0}};
  room.beta.fill(0.0);
  const double fs = 16000.0;
  const Eigen::Vector3d centre(14.0, 8.0, 2.0);
  const Eigen::Vector3d src = centre + 7.0 * LookDirection(2.4, 0.2);
  const Eigen::Matrix3Xd mics = AzureKinectArray().mic_positions_m.colwise() + centre;
  const Eigen::MatrixXf h =
      ComputeRir(room, src, mics, {.fs_hz = fs, .num_samples = 512, .highpass = false});
  const Eigen::VectorXf x = testing::WhiteNoise(4000, 21);
  const Eigen::MatrixXf y = testing::Convolve(h, x).cast<float>();
  for (Eigen::Index i = 0; i < mics.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < mics.cols(); ++j) {
      const double expected =
          ((mics.col(i) - src).norm() - (mics.col(j) - src).norm()) / room.c_mps * fs;
      EXPECT_NEAR(testing::GccPhatTdoa(y.row(i), y.row(j), 8, 0.9), expected, 0.05)
          << "pair " << i << "-" << j;
    }
  }
}

// The RIR energy Σh² falls strictly as β falls, uniformly or on one wall; β = 0 leaves exactly
// the direct path (the order-0 RIR).
TEST(Rir, EnergyFallsWithBetaAndZeroBetaLeavesTheDirectPath) {
  ShoeboxRoom room = SmallRoom();
  const Eigen::Vector3d src(1.1, 0.9, 1.4);
  for (bool highpass : {true, false}) {
    const RirOptions options{.fs_hz = 8000.0, .num_samples = 1600, .highpass = highpass};
    Eigen::VectorXd previous = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::max());
    for (double beta : {0.95, 0.9, 0.8, 0.6, 0.4, 0.2, 0.0}) {
      room.beta.fill(beta);
      const Eigen::VectorXd energy =
          ComputeRir(room, src, TwoMics(), options).cast<double>().rowwise().squaredNorm();
      for (Eigen::Index m = 0; m < 2; ++m) {
        EXPECT_LT(energy(m), previous(m)) << "β = " << beta << ", highpass " << highpass;
      }
      previous = energy;
    }
    EXPECT_TRUE(ComputeRir(room, src, TwoMics(), options) ==
                ComputeRir(room, src, TwoMics(), {.fs_hz = 8000.0,
                                                  .num_samples = 1600,
                                                  .max_order = 0,
                                                  .highpass = highpass}));
    // one wall at a time: x = 0 from 0.9 to 0 with the others at 0.8
    room.beta.fill(0.8);
    previous.setConstant(std::numeric_limits<double>::max());
    for (double beta : {0.9, 0.6, 0.3, 0.0}) {
      room.beta[0] = beta;
      const Eigen::VectorXd energy =
          ComputeRir(room, src, TwoMics(), options).cast<double>().rowwise().squaredNorm();
      for (Eigen::Index m = 0; m < 2; ++m) EXPECT_LT(energy(m), previous(m)) << "β_x1 = " << beta;
      previous = energy;
    }
  }
}

// Swapping source and omni receiver leaves the RIR unchanged.
TEST(Rir, Reciprocity) {
  ShoeboxRoom room = SmallRoom();
  room.beta = {0.9, 0.5, 0.8, 0.7, 0.6, 0.3};
  const Eigen::Vector3d a(1.1, 0.9, 1.4), b(2.9, 2.2, 0.7);
  const Eigen::MatrixXf ab = ComputeRir(room, a, b, {.fs_hz = 8000.0, .num_samples = 2000});
  const Eigen::MatrixXf ba = ComputeRir(room, b, a, {.fs_hz = 8000.0, .num_samples = 2000});
  EXPECT_LT((ab - ba).norm() / ab.norm(), 1e-6);
}

// Asymmetric β: only the wall x = 0 reflects, so the RIR is the direct path plus one pulse
// of Σ = β/(4πd') from the image (−s_x, s_y, s_z); mirroring the room about x = Lx/2 and moving
// the reflective wall to x = Lx gives the same RIR, while keeping it at x = 0 does not.
TEST(Rir, AsymmetricBetaGivesExpectedResponse) {
  ShoeboxRoom room{.size_m = {8.0, 6.0, 4.0}};
  room.beta = {0.8, 0.0, 0.0, 0.0, 0.0, 0.0};
  const Eigen::Vector3d src(1.5, 3.0, 2.0), mic(5.0, 2.0, 1.5);
  const RirOptions options{.fs_hz = 16000.0, .num_samples = 2048, .highpass = false};
  const Eigen::RowVectorXd h = ComputeRir(room, src, mic, options).row(0).cast<double>();
  const double cTs = room.c_mps / options.fs_hz;
  const double d_direct = (mic - src).norm();
  const double d_image = (mic - Eigen::Vector3d(-src.x(), src.y(), src.z())).norm();
  const auto window_sum = [&](double d_m) {
    const auto centre = static_cast<Eigen::Index>(d_m / cTs);
    return h.segment(centre - 60, 120).sum();
  };
  EXPECT_NEAR(window_sum(d_direct) * 4.0 * std::numbers::pi * d_direct, 1.0, 2e-3);
  EXPECT_NEAR(window_sum(d_image) * 4.0 * std::numbers::pi * d_image / 0.8, 1.0, 2e-3);
  EXPECT_NEAR(h.sum(),
              1.0 / (4.0 * std::numbers::pi * d_direct) + 0.8 / (4.0 * std::numbers::pi * d_image),
              1e-5);

  ShoeboxRoom mirrored = room;
  mirrored.beta = {0.0, 0.8, 0.0, 0.0, 0.0, 0.0};
  const auto mirror = [&](Eigen::Vector3d p) {
    p.x() = room.size_m.x() - p.x();
    return p;
  };
  const Eigen::RowVectorXd hm =
      ComputeRir(mirrored, mirror(src), mirror(mic), options).row(0).cast<double>();
  EXPECT_LT((hm - h).norm() / h.norm(), 1e-6);
  const Eigen::RowVectorXd hw =
      ComputeRir(room, mirror(src), mirror(mic), options).row(0).cast<double>();
  EXPECT_GT((hw - h).norm() / h.norm(), 0.1);
}

// Schroeder T60 (high-pass on) within 15 % of the image-energy prediction and between
// 0.9·Eyring and 1.2·Sabine (the shoebox image method decays slower than Eyring predicts).
TEST(Rir, SchroederT60MatchesPrediction) {
  for (double t60 : {0.2, 0.35}) {
    ShoeboxRoom room{.size_m = {4.0, 3.5, 2.5}};
    room.beta = SabineBetaFromT60(room.size_m, t60, room.c_mps);
    const double fs = 8000.0;
    const int N = static_cast<int>(2.0 * t60 * fs);
    const Eigen::Vector3d src(1.1, 0.9, 1.4), mic(2.9, 2.2, 0.7);
    const Eigen::RowVectorXd h =
        ComputeRir(room, src, mic, {.fs_hz = fs, .num_samples = N}).row(0).cast<double>();
    const double measured = SchroederT60_s(h.array().square().transpose(), fs);
    const double predicted = SchroederT60_s(ImageEnergy(room, src, mic, fs, N), fs);
    EXPECT_NEAR(measured / predicted, 1.0, 0.15) << "T60 " << t60;
    EXPECT_GT(measured, 0.9 * EyringT60_s(room)) << "T60 " << t60;
    EXPECT_LT(measured, 1.2 * SabineT60_s(room)) << "T60 " << t60;
  }
}

// The worker count does not change the result beyond float summation order.
TEST(Rir, ThreadCountDoesNotChangeResult) {
  const ShoeboxRoom room = SmallRoom();
  const Eigen::Vector3d src(1.1, 0.9, 1.4);
  const Eigen::MatrixXf one = ComputeRir(room, src, TwoMics(), {.fs_hz = 8000.0});
  const Eigen::MatrixXf three =
      ComputeRir(room, src, TwoMics(), {.fs_hz = 8000.0, .num_threads = 3});
  EXPECT_LT((one - three).norm() / one.norm(), 1e-6);
}

TEST(Rir, BadInputNamesParameterAndValue) {
  const ShoeboxRoom room = SmallRoom();
  const Eigen::Vector3d src(1.1, 0.9, 1.4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string outside = "m is not strictly inside the room (4, 3.5, 2.5) m";
  ExpectErrorContaining<InputError>([&] { ComputeRir(room, {4.5, 1.0, 1.0}, TwoMics()); },
                                    {"source = (4.5, 1, 1)", outside});
  Eigen::Matrix3Xd mics = TwoMics();
  mics(2, 1) = -0.1;
  ExpectErrorContaining<InputError>([&] { ComputeRir(room, src, mics); },
                                    {"microphone 1 = (2.54, 1.8, -0.1)", outside});
  mics(2, 1) = nan;
  ExpectErrorContaining<InputError>([&] { ComputeRir(room, src, mics); },
                                    {"microphone 1 = (2.54, 1.8, nan)", outside});
  ExpectErrorContaining<InputError>([&] { ComputeRir(room, {nan, 1.0, 1.0}, TwoMics()); },
                                    {"source = (nan, 1, 1)", outside});
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRir(room, src, TwoMics(), {.fs_hz = 0.0}); },
      {"RirOptions::fs_hz = 0", "violated: 250 <= fs_hz <= 384000"});
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRir(room, src, TwoMics(), {.fs_hz = nan}); },
      {"RirOptions::fs_hz = nan", "violated: 250 <= fs_hz <= 384000"});
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRir(room, src, TwoMics(), {.fs_hz = 200.0}); },
      {"RirOptions::fs_hz = 200", "violated: 250 <= fs_hz <= 384000"});
  ExpectErrorContaining<InputError>(
      [&] { ComputeRir(room, TwoMics().col(1), TwoMics()); },
      {"source = (2.54, 1.8, 1.25) m is at microphone 1 = (2.54, 1.8, 1.25) m",
       "1/(4 pi r) is infinite at r = 0"});
  ExpectErrorContaining<ConfigError>([&] { ComputeRir(room, src, TwoMics(), {.max_order = -2}); },
                                     {"RirOptions::max_order = -2", "violated: max_order >= -1"});
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRir(room, src, TwoMics(), {.num_threads = 0}); },
      {"RirOptions::num_threads = 0", "violated: num_threads >= 1"});
  ShoeboxRoom bad = room;
  bad.beta[1] = -0.2;
  ExpectErrorContaining<ConfigError>(
      [&] { ComputeRir(bad, src, TwoMics()); },
      {"ShoeboxRoom::beta[1] (wall x=Lx) = -0.2", "violated: 0 <= beta < 1"});
}

}  // namespace
}  // namespace doaslam::sim
