// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/candidate_grid.hpp"

#include <cmath>
#include <numbers>

#include "doaslam/error.hpp"

namespace doaslam {

void CandidateGridOptions::Validate() const {
  const char* owner = "CandidateGridOptions";
  DOASLAM_CHECK_RANGE(owner, num_azimuths, 3, 3600);
  // from sound in gases to sound in water
  DOASLAM_CHECK_RANGE(owner, speed_of_sound_mps, 100, 2000);
}

double WrapAngle_rad(double angle_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

int NearestAzimuthIndex(const Eigen::VectorXd& azimuth_rad, double target_rad) {
  int best = 0;
  double best_error = 10.0;
  for (int i = 0; i < azimuth_rad.size(); ++i) {
    const double error = std::abs(WrapAngle_rad(azimuth_rad[i] - target_rad));
    if (error < best_error) {
      best_error = error;
      best = i;
    }
  }
  return best;
}

int CandidateGrid::NearestIndex(double target_rad) const { return NearestAzimuthIndex(azimuth_rad, target_rad); }

CandidateGrid MakeCandidateGrid(const ArrayGeometry& array, const CandidateGridOptions& options) {
  options.Validate();
  array.Validate();
  const int num = options.num_azimuths;
  CandidateGrid grid{.azimuth_rad = Eigen::VectorXd(num),
                     .arrival_s = Eigen::MatrixXd(array.NumMics(), num)};
  const double step_rad = 2.0 * std::numbers::pi / num;
  for (int i = 0; i < num; ++i) {
    // theta_i = -175 deg + 5 deg * i for I = 72
    const double theta = -std::numbers::pi + (i + 1) * step_rad;
    grid.azimuth_rad[i] = theta;
    const Eigen::Vector3d u(std::cos(theta), std::sin(theta), 0.0);
    grid.arrival_s.col(i) = -(array.mic_positions_m.transpose() * u) / options.speed_of_sound_mps;
  }
  return grid;
}

}  // namespace doaslam
