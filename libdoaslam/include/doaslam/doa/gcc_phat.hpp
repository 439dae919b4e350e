// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <Eigen/Core>

#include "doaslam/doa/doa_localizer.hpp"

namespace doaslam {

/// GCC-PHAT + least-squares baseline options (ALGORITHMS.md §4).
struct GccPhatOptions {
  int window_frames = 8;  // S, frames whose PHAT cross-spectra are averaged
  int interpolation = 4;  // lag grid step = 1 / (interpolation * fs), refined by a parabola

  /// Throws ConfigError naming the field that breaks a constraint.
  void Validate() const;
};

/// Per pair a<b, the band-limited GCC-PHAT R_ab(tau) = sum_k Re{Psi_ab(k) e^{+j w_k tau}} is
/// searched for |tau| <= |p_a - p_b| / c; the lags tau_ab = t_a - t_b = -(p_a - p_b) . u / c give
/// u by least squares (pseudo-inverse, so planar arrays work) and azimuth atan2(u_y, u_x). The
/// weight map is one-hot at the nearest candidate, so the shared peak picker reports it.
class GccPhatLocalizer final : public DoaLocalizer {
 public:
  GccPhatLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                   const CandidateGridOptions& grid, const PeakOptions& peaks,
                   const GccPhatOptions& options);
  DoaMethod Method() const override { return DoaMethod::kGccPhat; }

 protected:
  void Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) override;

 private:
  GccPhatOptions options_;
  Eigen::MatrixXf cos_, sin_;  // F x L: cos / sin(w_k tau_l) per bin and candidate lag
  Eigen::VectorXf lags_s_;     // L candidate lags
  Eigen::VectorXf max_lag_s_;  // K, physical bound per pair
  Eigen::MatrixXd solve_;      // 3 x K: u = solve_ * (-c tau)
  Eigen::MatrixXcf history_;   // (F*K) x S PHAT cross-spectra ring
  Eigen::VectorXcf mean_;      // F*K
  Eigen::VectorXf re_, im_;    // F, one pair
  Eigen::VectorXf corr_;       // L
  Eigen::VectorXd tau_s_;      // K
  double speed_of_sound_mps_ = 343.0;
  int ring_pos_ = 0;
};

}  // namespace doaslam
