// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Leaderboard tables: methods × sequences, in the layout of the seed paper's Tables 1 and 2.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "doaslam/eval/doa_metrics.hpp"
#include "doaslam/eval/error_statistics.hpp"
#include "doaslam/eval/mask_metrics.hpp"

namespace doaslam::eval {

/// Everything measured for one method on one sequence. Optional fields are absent when they do
/// not apply (no ground truth, no DOA in the method, no masks in the sequence).
struct MethodResult {
  std::string sequence;
  std::string scenario;                       // simulated: the scenario its generator ran (one per
                                              // seed of it); empty for a recording
  std::string method;
  std::string failure;                        // non-empty: the run failed, with the reason
  std::optional<ErrorStatistics> ate_m;       // SE(3)-aligned ATE
  std::optional<ErrorStatistics> rpe_trans_m; // fixed 1 s delta
  std::optional<ErrorStatistics> rpe_rot_deg;
  std::optional<DoaMetrics> doa;              // gate 30 deg
  std::size_t frames = 0;                     // images processed
  std::size_t lost_frames = 0;                // images whose tracking was lost
  std::size_t uninitialised_frames = 0;       // images before the odometry started (no pose)
  double vo_fps = 0.0;                        // images per second of odometry time, one thread
  double pipeline_fps = 0.0;                  // images per wall-clock second of the whole run
  double doa_realtime_factor = 0.0;           // DOA compute time / audio duration (0 = no DOA)
  std::optional<MaskScores> zones;            // sound zones against sounding objects' pixels
  std::optional<double> moving_inlier_share;  // inlier keypoints on moving objects / all inliers
};

/// One row per result; empty cells for absent values (never NaN).
std::string LeaderboardCsv(const std::vector<MethodResult>& results);

/// Markdown: ATE RMSE per sequence and method (best per row in bold); when `vo` is among the
/// methods, each method's ATE against vo's (and vo+oracle's) over the sequences where both have
/// one (how many below vo, at most a third of it, at most 1.3x the oracle, geometric mean ratios);
/// when a scenario was simulated with several seeds, the median ATE over its seeds with the
/// range; DOA metrics per DOA method, speed per method (median over sequences), and zone/inlier
/// statistics when present.
/// `methods` fixes the column order.
std::string LeaderboardMarkdown(const std::vector<MethodResult>& results,
                                const std::vector<std::string>& methods);

}  // namespace doaslam::eval
