// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Runs one method of the family on one sequence: loads images, depth, masks and audio through
// dataset, feeds the fusion pipeline, and gathers what `run` writes and the leaderboard scores.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_weights.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/eval/mask_metrics.hpp"
#include "doaslam/fusion/pipeline.hpp"

namespace doaslam::apps {

struct RunRequest {
  MethodSpec method;
  PipelineOptions pipeline;
  std::string masks_dir;      // write each exclusion mask as PNG here (empty: no)
  bool keep_weights = false;  // keep the DOA weight map (for reports)
  std::optional<std::vector<DoaFrame>> doa;  // precomputed DOA (doa.txt peaks) instead of audio
  std::optional<double> source_radius_m;  // half-width of the sounding robots for range-aware
                                          // zones; unset: from objects.yaml, else the default
};

/// The source half-width the adaptive zones were widened with, and where it came from.
struct SourceRadius {
  double radius_m = 0.0;
  std::string origin;  // "--source-radius", "objects.yaml: <kinds>" or "default"
};

/// What the sequence's instance masks say of one image (only for sequences with masks).
struct FrameTruth {
  std::size_t inliers_on_moving = 0;  // the odometry's inlier keypoints on moving objects
  std::size_t inliers_counted = 0;    // its inlier keypoints inside the image
  // the exclusion mask against the pixels of the objects sounding at the image's time: those
  // doa_groundtruth.txt lists there, or without it those objects.yaml marks emits_sound
  std::optional<eval::MaskScores> zones;
};

struct RunOutput {
  Trajectory trajectory;                      // camera-to-world, one pose per image from the
                                              // odometry's initialisation on
  std::vector<vo::FrameResult> frames;        // per image
  std::vector<bool> dropped;                  // per image: dropped by the --realtime replay
  std::vector<std::optional<FrameTruth>> truth;  // per image; empty entries without a mask
  std::vector<dataset::DoaEstimate> doa;      // peaks of every DOA frame, sequence clock
  std::optional<dataset::DoaWeightTable> weights;  // with keep_weights and a DOA method
  PipelineTimings timings;
  std::optional<eval::MaskScores> zones;      // zones vs sounding objects' pixels (with masks)
  std::size_t inliers_on_moving = 0;          // inlier keypoints on moving objects (with masks)
  std::size_t inliers_counted = 0;            // inlier keypoints checked against the masks
  cv::Mat sample_frame;                       // the middle image with its mask drawn
  std::optional<SourceRadius> source_radius;  // methods with adaptive zones
};

/// The half-width of the widest sounding object of objects.yaml: half the diagonal of its
/// footprint (the widest it looks from any side), so a zone widened to it covers any of the
/// sequence's sounding robots; nullopt when no object sounds or has a size.
std::optional<double> SoundingSourceRadius_m(const std::vector<dataset::ObjectInfo>& objects);

/// Throws InputError when the method needs something the sequence lacks (audio and array for
/// DOA methods, masks for vo+oracle), when images, depth and calibration disagree (size, a
/// depth scale that puts the median depth outside 0.05–20 m), or for a --source-radius outside
/// (0, 5] m (the one objects.yaml gives is taken as it is). `progress(done, total)` is called
/// after every image.
RunOutput RunOnSequence(const dataset::Sequence& seq, const RunRequest& request,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

/// How many images ended in each tracking state, and on how many the odometry ran.
struct StateCounts {
  std::size_t lost = 0;
  std::size_t relocalised = 0;
  std::size_t not_initialised = 0;
  std::size_t keyframes = 0;
  std::size_t odometry_frames = 0;  // images the odometry was run on (not skipped by a warm-up)
};
StateCounts CountStates(const std::vector<vo::FrameResult>& frames);

/// CSV of per-image statistics: frame, t_s, state, features, matched, inliers, local points,
/// keyframe, the time of every stage (ms) and, from the instance masks, the inliers on moving
/// objects and the sounding objects' pixels and how many of them the exclusion mask covers
/// (empty cells where the sequence has no mask or the method no zones).
std::string FrameStatsCsv(const RunOutput& output);

/// The peaks of a DOA frame as doa.txt lines stamped `t_s`, appended to `out` (azimuths in
/// degrees; a peak's (-pi, pi] maps into (-180, 180]).
void AppendDoaEstimates(const DoaFrame& frame, double t_s, std::vector<dataset::DoaEstimate>& out);

/// doa.txt lines grouped into DOA frames (peaks only), for RunRequest::doa.
std::vector<DoaFrame> DoaFramesFromEstimates(const std::vector<dataset::DoaEstimate>& estimates);

/// The frames of a weight map (`doaslam doa --weights`) with their whole weights, and peaks picked
/// from them as the localiser picks them (`peaks`), for RunRequest::doa: the zones then grow as
/// in a run that localises the audio itself. Throws InputError naming `file` when the table's
/// azimuths are not the candidates of `grid` (to 1e-4 deg).
std::vector<DoaFrame> DoaFramesFromWeights(const dataset::DoaWeightTable& table, const CandidateGrid& grid,
                                           const PeakOptions& peaks, const std::filesystem::path& file);

}  // namespace doaslam::apps
