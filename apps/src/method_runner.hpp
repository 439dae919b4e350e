// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Runs one method of the family on one sequence: loads images, depth, masks and audio through
// dataset, feeds the fusion pipeline, and gathers what `run` writes and the leaderboard scores.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/eval/mask_metrics.hpp"
#include "doaslam/eval/report.hpp"
#include "doaslam/fusion/pipeline.hpp"

namespace doaslam::apps {

struct RunRequest {
  MethodSpec method;
  PipelineOptions pipeline;
  std::string masks_dir;      // write each exclusion mask as PNG here (empty: no)
  bool keep_weights = false;  // keep the DOA weight map (for reports)
  std::optional<std::vector<DoaFrame>> doa;  // precomputed DOA (doa.txt peaks) instead of audio
};

struct RunOutput {
  Trajectory trajectory;                      // camera-to-world, one pose per image
  std::vector<vo::FrameResult> frames;        // per image
  std::vector<dataset::DoaEstimate> doa;      // peaks of every DOA frame, sequence clock
  std::optional<eval::DoaWeightMap> weights;  // with keep_weights and a DOA method
  PipelineTimings timings;
  std::optional<eval::MaskScores> zones;      // zones vs sounding objects' pixels (with masks)
  std::size_t inliers_on_moving = 0;          // inlier keypoints on moving objects (with masks)
  std::size_t inliers_counted = 0;            // inlier keypoints checked against the masks
  cv::Mat sample_frame;                       // the middle image with its mask drawn
};

/// Throws InputError when the method needs something the sequence lacks (audio and array for
/// DOA methods, masks for vo+oracle), or when images, depth and calibration disagree (size, a
/// depth scale that puts the median depth outside 0.05–20 m). `progress(done, total)` is called
/// after every image.
RunOutput RunOnSequence(const dataset::Sequence& seq, const RunRequest& request,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

/// CSV of per-image statistics: frame, t_s, state, features, matched, inliers, local points,
/// keyframe and the time of every stage (ms).
std::string FrameStatsCsv(const RunOutput& output);

/// doa.txt lines grouped into DOA frames (peaks only), for RunRequest::doa.
std::vector<DoaFrame> DoaFramesFromEstimates(const std::vector<dataset::DoaEstimate>& estimates);

}  // namespace doaslam::apps
