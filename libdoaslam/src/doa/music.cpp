// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/music.hpp"

#include <algorithm>
#include <complex>
#include <string>

#include "doaslam/error.hpp"

namespace doaslam {

void MusicOptions::Validate() const {
  const char* owner = "MusicOptions";
  DOASLAM_CHECK_RANGE(owner, window_frames, 1, 10000);
  DOASLAM_CHECK_OPTION(owner, num_sources, num_sources >= 1);
}

MusicLocalizer::MusicLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                               const CandidateGridOptions& grid, const PeakOptions& peaks,
                               const MusicOptions& options)
    : DoaLocalizer(array, stft, grid, peaks),
      options_((options.Validate(), options)),
      eigen_(array.NumMics()) {
  const int m = NumMics();
  if (options_.num_sources >= m) {
    throw ConfigError("MusicOptions::num_sources = " + std::to_string(options_.num_sources) +
                      "; violated: num_sources < number of microphones (" + std::to_string(m) +
                      ")");
  }
  const int num_az = Grid().NumAzimuths();
  for (int b = 0; b < Stft().NumBins(); ++b) {
    Eigen::MatrixXcf a(m, num_az);
    for (int i = 0; i < num_az; ++i) {
      for (int mic = 0; mic < m; ++mic) {
        a(mic, i) =
            std::polar(1.0f, static_cast<float>(-Omega_radps(b) * Grid().arrival_s(mic, i)));
      }
    }
    steering_.push_back(std::move(a));
  }
  window_.assign(static_cast<std::size_t>(options_.window_frames),
                 Eigen::MatrixXcf::Zero(m, Stft().NumBins()));
  covariance_.resize(m, m);
  projection_.resize(m - options_.num_sources, num_az);
  pseudo_.resize(num_az);
  scores_.resize(num_az);
}

void MusicLocalizer::Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) {
  window_[static_cast<std::size_t>(ring_pos_)] = spectrum;
  ring_pos_ = (ring_pos_ + 1) % options_.window_frames;
  num_filled_ = std::min(num_filled_ + 1, options_.window_frames);
  const auto m = spectrum.rows();
  const auto noise_dim = m - options_.num_sources;
  scores_.setZero();
  for (Eigen::Index b = 0; b < spectrum.cols(); ++b) {
    // sliding-window spatial covariance of bin b
    covariance_.setZero();
    for (int s = 0; s < num_filled_; ++s) {
      covariance_.selfadjointView<Eigen::Lower>().rankUpdate(
          window_[static_cast<std::size_t>(s)].col(b));
    }
    eigen_.compute(covariance_);
    if (eigen_.info() != Eigen::Success) continue;
    // eigenvalues ascend: the first M - num_sources eigenvectors span the noise subspace
    projection_.noalias() = eigen_.eigenvectors().leftCols(noise_dim).adjoint() *
                            steering_[static_cast<std::size_t>(b)];
    pseudo_ = projection_.colwise().squaredNorm().transpose().cwiseMax(1e-12f).cwiseInverse();
    if (options_.normalize) pseudo_ /= pseudo_.maxCoeff();
    scores_ += pseudo_;
  }
  ScoresToWeights(scores_, weights);
}

}  // namespace doaslam
