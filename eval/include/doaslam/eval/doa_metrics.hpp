// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Frame-level DOA metrics (METRICS.md) and OSPA (Schuhmacher et al., IEEE TSP 56(8), 2008, as the
// LOCATA challenge evaluation uses it, Evers et al., IEEE/ACM TASLP 28, 2020).
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"

namespace doaslam::eval {

struct DoaMetricsOptions {
  double gate_deg = 30.0;          // matches farther than this are a miss plus a false alarm
  double ospa_cutoff_deg = 30.0;   // OSPA cutoff c
  double max_frame_diff_s = 0.004; // ground-truth and estimate frames pair when closer (half a hop)
  void Validate() const;
};

/// One ground-truth direction of one frame and the estimate the gated assignment gave it.
struct DoaTruthMatch {
  dataset::DoaLabel truth;
  std::optional<double> estimate_deg;  // none: missed
};

struct DoaMetrics {
  double gate_deg = 0.0;
  std::size_t frames = 0;          // frames with a ground-truth source or an estimate
  std::size_t truths = 0;          // sum over frames of active sources
  std::size_t estimates = 0;       // sum over frames of estimates
  std::size_t matched = 0;
  double mae_deg = 0.0;            // mean wrapped azimuth error of matched pairs (0 if none)
  double miss_rate = 0.0;          // unmatched truths / truths
  double false_alarm_rate = 0.0;   // unmatched estimates / truths
  double false_alarms_per_s = 0.0; // unmatched estimates / duration
  double precision = 0.0;          // matched / estimates
  double ospa1_deg = 0.0;          // mean OSPA, p = 1, over frames where either set is non-empty
  double ospa2_deg = 0.0;          // mean OSPA, p = 2
  std::map<int, double> detection_probability;  // per source id: matched frames / active frames
  std::vector<DoaTruthMatch> truth_matches;      // every ground-truth direction, in frame order
  double duration_s = 0.0;
};

/// |wrap_(-180,180](a - b)|, degrees.
double AzimuthDistanceDeg(double a_deg, double b_deg);

/// Matches estimates to active ground-truth sources frame by frame with the Hungarian method
/// (gated). Throws InputError when the ground truth is empty or frames never overlap.
DoaMetrics ComputeDoaMetrics(const std::vector<dataset::DoaLabel>& groundtruth,
                             const std::vector<dataset::DoaEstimate>& estimates,
                             const DoaMetricsOptions& options = {});

}  // namespace doaslam::eval
