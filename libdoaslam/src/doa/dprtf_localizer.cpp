// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/dprtf_localizer.hpp"

#include <cmath>

namespace doaslam {

namespace {

// The mixture over the free-field CGMM means (ALGORITHMS.md §3.1): 0.5 cos and 0.5 sin of each
// pair phase.
Cgmm MakeCgmm(const Eigen::MatrixXd& phase_rad, const CgmmOptions& options, int slots_per_bin) {
  return Cgmm(phase_rad.unaryExpr([](double p) { return static_cast<float>(0.5 * std::cos(p)); }),
              phase_rad.unaryExpr([](double p) { return static_cast<float>(0.5 * std::sin(p)); }),
              options, slots_per_bin);
}

}  // namespace

DprtfLocalizer::DprtfLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                               const CandidateGridOptions& grid, const PeakOptions& peaks,
                               const DprtfOptions& dprtf, const CgmmOptions& cgmm)
    : DoaLocalizer(array, stft, grid, peaks),
      estimator_(array.NumMics(), stft.NumBins(), dprtf),
      cgmm_(MakeCgmm(PairPhases_rad(), cgmm, estimator_.NumPairs())) {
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
