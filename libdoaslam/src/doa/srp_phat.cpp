// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/srp_phat.hpp"

#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam {

void SrpPhatOptions::Validate() const {
  DOASLAM_CHECK_RANGE("SrpPhatOptions", window_frames, 1, 10000);
}

SrpPhatLocalizer::SrpPhatLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                                   const CandidateGridOptions& grid, const PeakOptions& peaks,
                                   const SrpPhatOptions& options)
    : DoaLocalizer(array, stft, grid, peaks), options_((options.Validate(), options)) {
  const int m = NumMics();
  const int f = Stft().NumBins();
  const int num_pairs = m * (m - 1) / 2;
  const int num_az = Grid().NumAzimuths();
  const Eigen::MatrixXd phase_rad = PairPhases_rad();
  steer_re_ = phase_rad.unaryExpr([](double p) { return static_cast<float>(std::cos(p)); });
  steer_im_ = phase_rad.unaryExpr([](double p) { return static_cast<float>(std::sin(p)); });
  psi_re_.resize(f * num_pairs);
  psi_im_.resize(f * num_pairs);
  history_ = Eigen::MatrixXf::Zero(num_az, options_.window_frames);
  scores_.resize(num_az);
}

void SrpPhatLocalizer::Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) {
  const auto m = spectrum.rows();
  // PHAT-weighted cross-spectra of every pair and bin
  Eigen::Index col = 0;
  for (Eigen::Index b = 0; b < spectrum.cols(); ++b) {
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = i + 1; j < m; ++j, ++col) {
        const std::complex<float> cross = spectrum(i, b) * std::conj(spectrum(j, b));
        const float mag = std::abs(cross);
        const std::complex<float> psi = mag > 1e-20f ? cross / mag : std::complex<float>(0.0f);
        psi_re_[col] = psi.real();
        psi_im_[col] = psi.imag();
      }
    }
  }
  // Re{psi * e^{j phase}} = psi_re cos - psi_im sin, for all candidates at once
  history_.col(ring_pos_).noalias() = steer_re_ * psi_re_;
  history_.col(ring_pos_).noalias() -= steer_im_ * psi_im_;
  ring_pos_ = (ring_pos_ + 1) % options_.window_frames;
  scores_ = history_.rowwise().sum();
  ScoresToWeights(scores_, weights);
}

}  // namespace doaslam
