// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/doa_localizer.hpp"

#include <cmath>
#include <numbers>

#include "doaslam/error.hpp"

namespace doaslam {

std::string ToString(DoaMethod method) {
  switch (method) {
    case DoaMethod::kDprtf:
      return "dprtf";
    case DoaMethod::kSrpPhat:
      return "srp-phat";
    case DoaMethod::kGccPhat:
      return "gcc-phat";
    case DoaMethod::kMusic:
      return "music";
    case DoaMethod::kNormMusic:
      return "normmusic";
  }
  return "unknown";
}

DoaMethod ParseDoaMethod(const std::string& name) {
  for (DoaMethod m : {DoaMethod::kDprtf, DoaMethod::kSrpPhat, DoaMethod::kGccPhat,
                      DoaMethod::kMusic, DoaMethod::kNormMusic}) {
    if (ToString(m) == name) return m;
  }
  throw InputError("unknown DOA method '" + name +
                   "' (known: dprtf, srp-phat, gcc-phat, music, normmusic)");
}

DoaLocalizer::DoaLocalizer(const ArrayGeometry& array, const StftOptions& stft,
                           const CandidateGridOptions& grid, const PeakOptions& peaks)
    : grid_(MakeCandidateGrid(array, grid)),
      peak_options_((peaks.Validate(), peaks)),
      stft_(array.NumMics(), stft) {
  frame_.weights = Eigen::VectorXf::Constant(grid_.NumAzimuths(),
                                             1.0f / static_cast<float>(grid_.NumAzimuths()));
  frame_.peaks.reserve(static_cast<std::size_t>(peaks.max_peaks) + 1);
}

std::vector<DoaFrame> DoaLocalizer::Process(const Eigen::Ref<const Eigen::MatrixXf>& samples) {
  std::vector<DoaFrame> frames;
  Push(samples, [&](const DoaFrame& frame) { frames.push_back(frame); });
  return frames;
}

void DoaLocalizer::ScoresToWeights(const Eigen::VectorXf& scores, Eigen::VectorXf& weights) {
  const float lo = scores.minCoeff();
  const float sum = scores.sum() - lo * static_cast<float>(scores.size());
  if (!(sum > 0.0f) || !std::isfinite(sum)) {
    weights.setConstant(1.0f / static_cast<float>(scores.size()));
    return;
  }
  weights = (scores.array() - lo) / sum;
}

double DoaLocalizer::Omega_radps(int band_index) const {
  return 2.0 * std::numbers::pi * Stft().BinFrequency_hz(Stft().first_bin + band_index);
}

Eigen::MatrixXd DoaLocalizer::PairPhases_rad() const {
  const auto m = grid_.arrival_s.rows();
  const auto num_pairs = m * (m - 1) / 2;
  Eigen::MatrixXd phase(grid_.NumAzimuths(), Stft().NumBins() * num_pairs);
  for (int b = 0; b < Stft().NumBins(); ++b) {
    const double omega = Omega_radps(b);
    Eigen::Index col = b * num_pairs;
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = i + 1; j < m; ++j, ++col) {
        for (int a = 0; a < grid_.NumAzimuths(); ++a) {
          phase(a, col) = omega * (grid_.arrival_s(i, a) - grid_.arrival_s(j, a));
        }
      }
    }
  }
  return phase;
}

void DoaLocalizer::CheckInput(const Eigen::Ref<const Eigen::MatrixXf>& samples) const {
  if (samples.rows() != NumMics()) {
    throw InputError("DoaLocalizer: " + std::to_string(samples.rows()) +
                     " channels pushed, the array has " + std::to_string(NumMics()) +
                     " microphones");
  }
  if (!samples.allFinite()) throw InputError("DoaLocalizer: non-finite audio sample");
}

}  // namespace doaslam
