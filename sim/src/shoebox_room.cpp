// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/shoebox_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

// 24·ln(10): the −60 dB decay constant of the Sabine and Eyring formulas.
const double kDecay60 = 24.0 * std::numbers::ln10;

std::string Point(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

double AbsorptionArea_m2(const ShoeboxRoom& room) {
  double a = 0.0;
  for (int w = 0; w < 6; ++w) {
    const double beta = room.beta[static_cast<std::size_t>(w)];
    a += room.WallArea_m2(w) * (1.0 - beta * beta);
  }
  return a;
}

}  // namespace

double ShoeboxRoom::SurfaceArea_m2() const {
  return 2.0 * (size_m.x() * size_m.y() + size_m.y() * size_m.z() + size_m.x() * size_m.z());
}

double ShoeboxRoom::WallArea_m2(int w) const {
  DOASLAM_ASSERT(w >= 0 && w < 6, "wall index out of range");
  if (w < 2) return size_m.y() * size_m.z();
  if (w < 4) return size_m.x() * size_m.z();
  return size_m.x() * size_m.y();
}

void ShoeboxRoom::Validate() const {
  for (int a = 0; a < 3; ++a) {
    if (!(size_m[a] > 0.0 && size_m[a] <= 1000.0)) {
      throw ConfigError("ShoeboxRoom::size_m = " + Point(size_m) +
                        "; violated: every side > 0 and <= 1000 m");
    }
  }
  for (std::size_t w = 0; w < 6; ++w) {
    if (!(beta[w] >= 0.0 && beta[w] < 1.0)) {
      throw ConfigError("ShoeboxRoom::beta[" + std::to_string(w) + "] (wall " + kWallNames[w] +
                        ") = " + ::doaslam::detail::ValueToString(beta[w]) +
                        "; violated: 0 <= beta < 1");
    }
  }
  // from sound in gases to sound in water
  DOASLAM_CHECK_RANGE("ShoeboxRoom", c_mps, 100.0, 2000.0);
}

bool IsInsideRoom(const ShoeboxRoom& room, const Eigen::Vector3d& p_m) {
  return p_m.allFinite() && (p_m.array() > 0.0).all() && (p_m.array() < room.size_m.array()).all();
}

void CheckInsideRoom(const ShoeboxRoom& room, const Eigen::Vector3d& p_m, const std::string& what) {
  if (!IsInsideRoom(room, p_m)) {
    throw InputError(what + " = " + Point(p_m) + " m is not strictly inside the room " +
                     Point(room.size_m) + " m (origin at a corner)");
  }
}

void CheckSourceApart(const Eigen::Vector3d& source_m, const Eigen::Vector3d& receiver_m,
                      const std::string& what) {
  if ((receiver_m - source_m).norm() < 1e-9) {
    throw InputError("source = " + Point(source_m) + " m is at " + what + " = " +
                     Point(receiver_m) +
                     " m: the direct path's amplitude 1/(4 pi r) is infinite at r = 0");
  }
}

std::array<double, 6> SabineBetaFromT60(const Eigen::Vector3d& size_m, double t60_s, double c_mps) {
  if (!(std::isfinite(t60_s) && t60_s > 0.0)) {
    throw InputError("t60_s = " + ::doaslam::detail::ValueToString(t60_s) +
                     "; violated: finite and > 0 s");
  }
  ShoeboxRoom room{.size_m = size_m, .c_mps = c_mps};
  room.Validate();
  // Sabine inversion, ALGORITHMS.md §7.1
  const double alpha = kDecay60 * room.Volume_m3() / (c_mps * room.SurfaceArea_m2() * t60_s);
  if (alpha > 1.0) {
    throw InputError("t60_s = " + ::doaslam::detail::ValueToString(t60_s) +
                     " is impossible for a " + Point(size_m) + " m room: it needs absorption " +
                     ::doaslam::detail::ValueToString(alpha) + " > 1 (shortest possible T60 " +
                     ::doaslam::detail::ValueToString(t60_s * alpha) + " s)");
  }
  std::array<double, 6> beta{};
  beta.fill(std::sqrt(1.0 - alpha));
  return beta;
}

double SabineT60_s(const ShoeboxRoom& room) {
  const double a = AbsorptionArea_m2(room);
  if (a <= 0.0) return std::numeric_limits<double>::infinity();
  return kDecay60 * room.Volume_m3() / (room.c_mps * a);
}

double EyringT60_s(const ShoeboxRoom& room) {
  const double mean_alpha = AbsorptionArea_m2(room) / room.SurfaceArea_m2();
  if (mean_alpha <= 0.0) return std::numeric_limits<double>::infinity();
  if (mean_alpha >= 1.0) return 0.0;
  return -kDecay60 * room.Volume_m3() /
         (room.c_mps * room.SurfaceArea_m2() * std::log(1.0 - mean_alpha));
}

int DefaultRirSamples(const ShoeboxRoom& room, double fs_hz) {
  // rir_generator.cpp: Sabine T60 from the wall β, clamped to 0.128 s
  const double t60_s = std::max(SabineT60_s(room), 0.128);
  return static_cast<int>(t60_s * fs_hz);
}

}  // namespace doaslam::sim
