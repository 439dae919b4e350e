// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/gcc_phat.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "doaslam/error.hpp"

namespace doaslam {

void GccPhatOptions::Validate() const {
  const char* owner = "GccPhatOptions";
  DOASLAM_CHECK_RANGE(owner, window_frames, 1, 10000);
  DOASLAM_CHECK_RANGE(owner, interpolation, 1, 64);
}

GccPhatLocalizer::GccPhatLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                                   const CandidateGridOptions& grid, const PeakOptions& peaks,
                                   const GccPhatOptions& options)
    : DoaLocalizer(array, stft, grid, peaks),
      options_((options.Validate(), options)),
      speed_of_sound_mps_(grid.speed_of_sound_mps) {
  const int m = NumMics();
  const int num_pairs = m * (m - 1) / 2;
  const int f = Stft().NumBins();
  // pair baselines: tau_ab = -(p_a - p_b) . u / c, so u = pinv(G) (-c tau) with G rows p_a - p_b
  Eigen::MatrixXd G(num_pairs, 3);
  max_lag_s_.resize(num_pairs);
  int pair = 0;
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b, ++pair) {
      const Eigen::Vector3d d = array.mic_positions_m.col(a) - array.mic_positions_m.col(b);
      G.row(pair) = d.transpose();
      max_lag_s_[pair] = static_cast<float>(d.norm() / speed_of_sound_mps_);
    }
  }
  solve_ = G.completeOrthogonalDecomposition().pseudoInverse();
  // candidate lags on a grid interpolation times finer than the sample period
  const double step_s = 1.0 / (options_.interpolation * Stft().sample_rate_hz);
  const auto half = static_cast<int>(std::ceil(max_lag_s_.maxCoeff() / step_s)) + 1;
  lags_s_.resize(2 * half + 1);
  for (int l = 0; l < lags_s_.size(); ++l) lags_s_[l] = static_cast<float>((l - half) * step_s);
  cos_.resize(f, lags_s_.size());
  sin_.resize(f, lags_s_.size());
  for (int k = 0; k < f; ++k) {
    for (int l = 0; l < lags_s_.size(); ++l) {
      const double phase = Omega_radps(k) * lags_s_[l];
      cos_(k, l) = static_cast<float>(std::cos(phase));
      sin_(k, l) = static_cast<float>(std::sin(phase));
    }
  }
  history_ = Eigen::MatrixXcf::Zero(f * num_pairs, options_.window_frames);
  mean_.resize(f * num_pairs);
  re_.resize(f);
  im_.resize(f);
  corr_.resize(lags_s_.size());
  tau_s_.resize(num_pairs);
}

void GccPhatLocalizer::Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) {
  const auto m = spectrum.rows();
  const auto f = spectrum.cols();
  const auto num_pairs = m * (m - 1) / 2;
  // PHAT cross-spectra of this frame, row pair * F + k, into the ring
  Eigen::Index pair = 0;
  for (Eigen::Index a = 0; a < m; ++a) {
    for (Eigen::Index b = a + 1; b < m; ++b, ++pair) {
      for (Eigen::Index k = 0; k < f; ++k) {
        const std::complex<float> cross = spectrum(a, k) * std::conj(spectrum(b, k));
        const float mag = std::sqrt(std::norm(cross));
        history_(pair * f + k, ring_pos_) = mag > 1e-20f ? cross / mag : std::complex<float>(0.0f);
      }
    }
  }
  ring_pos_ = (ring_pos_ + 1) % options_.window_frames;
  mean_ = history_.rowwise().sum();
  const double step_s = lags_s_[1] - lags_s_[0];
  for (pair = 0; pair < num_pairs; ++pair) {
    // R(tau) = sum_k Re{Psi(k) e^{+j w_k tau}}, largest within the physical lag bound
    re_ = mean_.segment(pair * f, f).real();
    im_ = mean_.segment(pair * f, f).imag();
    corr_.noalias() = cos_.transpose() * re_;
    corr_.noalias() -= sin_.transpose() * im_;
    Eigen::Index best = -1;
    for (Eigen::Index l = 0; l < corr_.size(); ++l) {
      if (std::abs(lags_s_[l]) > max_lag_s_[pair] + 0.5 * step_s) continue;
      if (best < 0 || corr_[l] > corr_[best]) best = l;
    }
    double tau = lags_s_[best];
    if (best > 0 && best + 1 < corr_.size()) {
      // parabolic refinement through the peak and its neighbours
      const double y0 = corr_[best - 1], y1 = corr_[best], y2 = corr_[best + 1];
      const double denom = y0 - 2.0 * y1 + y2;
      if (denom < 0.0) tau += std::clamp(0.5 * (y0 - y2) / denom, -0.5, 0.5) * step_s;
    }
    tau_s_[pair] = tau;
  }
  // least-squares direction, then the weight map one-hot at the nearest candidate
  const Eigen::Vector3d u = solve_ * (-speed_of_sound_mps_ * tau_s_);
  weights.setZero();
  weights[Grid().NearestIndex(std::atan2(u.y(), u.x()))] = 1.0f;
}

}  // namespace doaslam
