// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The two-thread audio-visual odometry pipeline: an audio thread runs the DOA localiser and hands
// its frames to the vision thread through a bounded queue; the vision thread turns the DOA frames
// of each image into sound zones, masks them and runs the RGB-D odometry on what remains.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/doa/make_localizer.hpp"
#include "doaslam/fusion/doa_time_association.hpp"
#include "doaslam/fusion/method.hpp"
#include "doaslam/fusion/zone_masker.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"

namespace doaslam {

/// DOA settings for noise-emitting robots. Li et al.'s minimum-statistics thresholds (sTh 2.808,
/// nTh 2.524) are made for speech, whose power dips between syllables; a robot's motor and
/// rolling noise is nearly stationary, so at those thresholds every bin of a continuously driving
/// robot is classified as noise after one minimum-statistics window and the robot disappears.
/// Thresholds just above the minimum (sTh 1.2, nTh 1.0) keep such sources. Robots also drive at
/// the same time, all of them broadband: the mixture weights are updated by the bin-level
/// recursive EM (CgmmUpdate::kBinRecursiveEm), which assigns each bin's 21 pair features to one
/// source together, so that the quieter robots keep the weight of the bins they dominate (on sp4,
/// five robots: 34 % of the true directions detected instead of 21 %; docs/ALGORITHMS.md §3.4).
DoaOptions RobotNoiseDoaOptions();

struct PipelineOptions {
  DoaOptions doa = RobotNoiseDoaOptions();  // localiser settings (the method comes from MethodSpec)
  ZoneMaskerOptions zones;        // zone geometry (adaptive/fixed/depth come from MethodSpec)
  double fixed_half_width_deg = 10.0;  // half-width of the vo+doa zones
  vo::RgbdOdometryOptions odometry;  // RGB-D odometry
  DoaAssociation association = DoaAssociation::kUnion;  // DOA frames per image
  // DOA methods start the odometry this long after the first audio sample: the localiser's noise
  // floor (DprtfOptions::warmup_frames) and mixture weights, starting uniform, take that long to
  // show a source (ALGORITHMS.md §5.6), and a map begun earlier keeps points on the robots it
  // could not yet mask; images before are kNotInitialised
  double doa_warmup_s = 0.8;
  int audio_chunk_samples = 1024; // samples pushed to the localiser per step
  int queue_frames = 256;         // capacity of the DOA -> vision queue, frames
  bool realtime = false;          // replay at sensor rate; images the vision thread is late for are dropped
  void Validate() const;
};

/// One camera image and what the method may use.
struct RgbdInput {
  double t_s = 0.0;      // on the sequence clock
  cv::Mat image;         // CV_8UC3 BGR
  cv::Mat depth_m;       // CV_32F metres
  cv::Mat oracle_mask;   // CV_8U, non-zero on moving objects (vo+oracle only)
};

struct PipelineFrame {
  vo::FrameResult odometry;      // pose, state and statistics (for a dropped image: the last pose)
  cv::Mat mask;                  // the exclusion mask used (empty: none)
  std::vector<SoundZone> zones;  // the sound zones behind the mask
  bool dropped = false;          // realtime mode: not processed, the vision thread was late
};

struct PipelineTimings {
  std::size_t images = 0;         // images offered
  std::size_t dropped = 0;        // of which dropped (realtime mode)
  std::size_t doa_frames = 0;     // DOA frames produced
  double doa_compute_s = 0.0;     // time inside the localiser (audio thread)
  double vo_compute_s = 0.0;      // time inside the odometry (vision thread)
  double mask_compute_s = 0.0;    // time building sound zones and masks (vision thread)
  double wall_s = 0.0;            // whole run
  double audio_duration_s = 0.0;  // length of the audio processed
};

class FusionPipeline {
 public:
  /// Throws ConfigError for invalid options; InputError when a DOA method has no array geometry.
  FusionPipeline(const MethodSpec& method, const PinholeCamera& camera,
                 const Eigen::Isometry3d& cam_from_array, const std::optional<ArrayGeometry>& array,
                 const PipelineOptions& options = {});

  /// Runs to the end of the images. `audio` (channels x samples, first sample at audio_start_s)
  /// is required by DOA methods and ignored otherwise. Calls on_frame for every image and on_doa
  /// for every DOA frame (t_s on the sequence clock), both on the calling thread.
  PipelineTimings Run(const AudioSignal* audio, double audio_start_s, double image_interval_s,
                      const std::function<bool(RgbdInput&)>& next_image,
                      const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame,
                      const std::function<void(const DoaFrame&)>& on_doa = {});

  /// As Run, with DOA frames computed earlier (t_s on the sequence clock, sorted; weights of the
  /// grid size, or empty for peaks only) in place of the audio thread's localiser; the odometry
  /// waits doa_warmup_s after audio_start_s as in Run.
  PipelineTimings RunWithDoa(const std::vector<DoaFrame>& doa_frames, double audio_start_s,
                             double image_interval_s,
                             const std::function<bool(RgbdInput&)>& next_image,
                             const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame);

  const MethodSpec& Method() const { return method_; }

 private:
  PipelineTimings Execute(const AudioSignal* audio, double audio_start_s,
                          const std::vector<DoaFrame>* doa_frames, double image_interval_s,
                          const std::function<bool(RgbdInput&)>& next_image,
                          const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame,
                          const std::function<void(const DoaFrame&)>& on_doa);

  MethodSpec method_;
  PinholeCamera camera_;
  Eigen::Isometry3d cam_from_array_;
  std::optional<ArrayGeometry> array_;
  PipelineOptions options_;
};

}  // namespace doaslam
