// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/dprtf_localizer.hpp"

#include <cmath>

namespace doaslam {

namespace {

// Free-field CGMM means (ALGORITHMS.md §3.1): 0.5 cos or 0.5 sin of each pair phase.
Eigen::MatrixXf Templates(const Eigen::MatrixXd& phase_rad, bool imaginary) {
  return phase_rad.unaryExpr([imaginary](double p) {
    return static_cast<float>(0.5 * (imaginary ? std::sin(p) : std::cos(p)));
  });
}

}  // namespace

DprtfLocalizer::DprtfLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                               const CandidateGridOptions& grid, const PeakOptions& peaks,
                               const DprtfOptions& dprtf, const CgmmOptions& cgmm)
    : DoaLocalizer(array, stft, grid, peaks),
      estimator_(array.NumMics(), stft.NumBins(), dprtf),
      cgmm_(Templates(PairPhases_rad(), false), Templates(PairPhases_rad(), true), cgmm,
            estimator_.NumPairs()) {
  const auto capacity = static_cast<std::size_t>(estimator_.NumBins() * estimator_.NumPairs());
  features_.value.reserve(capacity);
  features_.slot.reserve(capacity);
}

void DprtfLocalizer::Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) {
  if (estimator_.Update(spectrum, features_) > 0) {
    cgmm_.Update(features_);
  } else {
    cgmm_.Decay();
  }
  weights = cgmm_.Weights().cast<float>();
}

}  // namespace doaslam
