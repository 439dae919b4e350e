// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/peak_picker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "doaslam/error.hpp"

namespace doaslam {

void PeakOptions::Validate() const {
  const char* owner = "PeakOptions";
  DOASLAM_CHECK_OPTION(owner, min_weight, std::isfinite(min_weight) && min_weight >= 0);
  DOASLAM_CHECK_RANGE(owner, max_peaks, 1, 1000);
}

void PickPeaks(const Eigen::VectorXf& weights, const CandidateGrid& grid,
               const PeakOptions& options, std::vector<DoaPeak>& peaks) {
  DOASLAM_ASSERT(weights.size() == grid.NumAzimuths(), "one weight per candidate azimuth");
  peaks.clear();
  const auto num = static_cast<int>(weights.size());
  const auto capacity = static_cast<std::size_t>(options.max_peaks) + 1;
  // keep the strongest max_peaks + 1 local maxima above min_weight, sorted by weight
  for (int i = 0; i < num; ++i) {
    const float w = weights[i];
    if (!(w > options.min_weight)) continue;
    const float w_left = weights[(i + num - 1) % num], w_right = weights[(i + 1) % num];
    if (!(w > w_left && w > w_right)) continue;
    double azimuth_rad = grid.azimuth_rad[i];
    if (options.refine) {
      // the grid is uniform (CandidateGrid); a strict maximum makes the denominator negative
      const double delta = 0.5 * (w_left - w_right) / (w_left - 2.0 * w + w_right);
      azimuth_rad = WrapAngle_rad(azimuth_rad + delta * 2.0 * std::numbers::pi / num);
    }
    const DoaPeak peak{.azimuth_rad = azimuth_rad, .weight = w};
    const auto pos = std::find_if(peaks.begin(), peaks.end(),
                                  [&](const DoaPeak& p) { return p.weight < peak.weight; }) -
                     peaks.begin();
    if (peaks.size() == capacity) {
      if (static_cast<std::size_t>(pos) == capacity) continue;
      peaks.pop_back();
    }
    peaks.insert(peaks.begin() + pos, peak);
  }
  // with more local maxima than max_peaks, only those strictly above the next one survive
  if (peaks.size() == capacity) {
    const double threshold = peaks.back().weight;
    peaks.pop_back();
    while (!peaks.empty() && !(peaks.back().weight > threshold)) peaks.pop_back();
  }
}

}  // namespace doaslam
