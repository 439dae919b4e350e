// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The self-contained HTML report of a leaderboard run: tables plus, per sequence, trajectories,
// ATE over time, the DOA weight map with ground-truth tracks, and a frame with its sound zones.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/eval/trajectory_error.hpp"

namespace doaslam::eval {

/// DOA weights over time: column k holds the weights of the frame at t_s[k].
struct DoaWeightMap {
  std::string method;            // e.g. "dprtf"
  std::vector<double> t_s;       // frame centres on the sequence clock
  Eigen::VectorXd azimuth_rad;   // I candidate azimuths
  Eigen::MatrixXf weights;       // I x t_s.size()
};

struct ReportSequence {
  std::string name;
  Trajectory groundtruth;                                  // camera-to-world
  std::vector<std::pair<std::string, Trajectory>> estimates;  // per method, camera-to-world
  std::vector<std::pair<std::string, AteResult>> ate;         // per method (alignment, errors)
  std::optional<DoaWeightMap> doa;
  std::vector<dataset::DoaLabel> doa_groundtruth;
  cv::Mat sample_frame;        // BGR with the sound zones drawn, or empty
  std::string sample_caption;
};

/// The whole page as one string; images are inline (SVG and base64 PNG), no external files.
/// `tables_markdown` is LeaderboardMarkdown's output, rendered as HTML tables.
std::string ReportHtml(const std::string& title, const std::string& tables_markdown,
                       const std::vector<ReportSequence>& sequences);

}  // namespace doaslam::eval
