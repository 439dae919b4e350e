// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/dataset/association.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/objects.hpp"
#include "doaslam/dataset/sequence_info.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::dataset {

struct SequenceOptions {
  AssociationOptions association;                    // rgb/depth pairing (TUM rule)
  std::optional<std::filesystem::path> calibration;  // overrides calibration.yaml
};

/// An associated colour/depth pair.
struct RgbdFrame {
  double rgb_t_s = 0.0;
  double depth_t_s = 0.0;
  std::string rgb_path;    // relative to the sequence folder
  std::string depth_path;  // relative to the sequence folder
};

/// A sequence folder (doaslam format version 1, or a plain TUM RGB-D folder), validated on Open.
/// Lists, metadata and ground truth are read eagerly; images and audio samples on request.
class Sequence {
 public:
  /// Reads and checks everything but the image and audio samples. Throws InputError/IoError naming
  /// the file and line for any problem (see docs/FORMAT.md).
  static Sequence Open(const std::filesystem::path& dir, const SequenceOptions& options = {});

  const std::filesystem::path& Dir() const { return dir_; }
  const std::optional<SequenceInfo>& Info() const { return info_; }
  const Calibration& GetCalibration() const { return calibration_; }
  /// Where the calibration came from, e.g. "calibration.yaml" or a default-intrinsics note.
  const std::string& CalibrationSource() const { return calibration_source_; }
  /// Non-fatal remarks a user should see (such as default intrinsics).
  const std::vector<std::string>& Warnings() const { return warnings_; }

  const std::vector<StampedPath>& RgbList() const { return rgb_; }
  const std::vector<StampedPath>& DepthList() const { return depth_; }
  const std::vector<RgbdFrame>& Frames() const { return frames_; }

  /// The loaders throw InputError naming the file when it does not decode as its kind or its
  /// size is not the calibration's (Open checks only the first image of each list).
  cv::Mat LoadRgb(std::size_t frame) const;      // CV_8UC3, BGR
  cv::Mat LoadDepth_m(std::size_t frame) const;  // CV_32F metres, 0 = no data
  /// Instance mask (CV_16U ids) of the colour image nearest in time (|dt| < 1 ms), or empty when none.
  cv::Mat LoadMaskNear(double t_s) const;

  const std::optional<Trajectory>& GroundTruth() const { return groundtruth_; }

  bool HasAudio() const { return audio_stamp_.has_value(); }
  const std::optional<WavInfo>& AudioHeader() const { return audio_header_; }
  const std::optional<AudioStamp>& AudioStart() const { return audio_stamp_; }
  /// All audio samples, resampled with libsamplerate when `sample_rate_hz` is given.
  AudioSignal LoadAudio(std::optional<double> sample_rate_hz = std::nullopt) const;

  const std::optional<std::vector<DoaLabel>>& DoaGroundTruth() const { return doa_groundtruth_; }
  const std::vector<ObjectInfo>& Objects() const { return objects_; }
  const std::map<int, Trajectory>& ObjectTrajectories() const { return object_trajectories_; }
  const std::vector<StampedPath>& MaskList() const { return masks_; }

  /// True when writing `path` could overwrite what the sequence is made of: one of the format's
  /// files in its folder (docs/FORMAT.md), or a path in or equal to a folder of its colour, depth
  /// or mask images or object poses. Outputs of a run on the sequence are checked against it.
  bool Owns(const std::filesystem::path& path) const;

 private:
  std::filesystem::path dir_;
  std::optional<SequenceInfo> info_;
  Calibration calibration_;
  std::string calibration_source_;
  std::vector<std::string> warnings_;
  std::vector<StampedPath> rgb_, depth_, masks_;
  std::vector<RgbdFrame> frames_;
  std::optional<Trajectory> groundtruth_;
  std::optional<WavInfo> audio_header_;
  std::optional<AudioStamp> audio_stamp_;
  std::optional<std::vector<DoaLabel>> doa_groundtruth_;
  std::vector<ObjectInfo> objects_;
  std::map<int, Trajectory> object_trajectories_;
};

}  // namespace doaslam::dataset
