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
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/objects.hpp"
#include "doaslam/dataset/sequence_info.hpp"
#include "doaslam/dataset/tum_list.hpp"
#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::dataset {

/// Writes a sequence into a hidden temporary sibling folder and renames it into place on Commit(),
/// so an interrupted run never leaves a folder that looks complete. Without Commit() the temporary
/// folder is removed.
class SequenceWriter {
 public:
  /// Throws IoError if `dir` exists and `overwrite` is false (the CLI's --force), or if the parent
  /// folder does not exist.
  SequenceWriter(std::filesystem::path dir, bool overwrite);
  ~SequenceWriter();
  SequenceWriter(const SequenceWriter&) = delete;
  SequenceWriter& operator=(const SequenceWriter&) = delete;

  /// The temporary folder being filled.
  const std::filesystem::path& StagingDir() const { return staging_; }

  void SetInfo(const SequenceInfo& info) { info_ = info; }
  void SetCalibration(const Calibration& calibration);
  void AddRgb(double t_s, const cv::Mat& bgr8);           // CV_8UC3
  void AddDepth(double t_s, const cv::Mat& depth_units);  // CV_16UC1, metres x depth_scale
  void AddMask(double t_s, const cv::Mat& instance_ids);  // CV_16UC1
  void SetGroundTruth(const Trajectory& world_from_cam);
  void SetAudio(const AudioSignal& signal, double t_first_sample_s);
  void SetDoaGroundTruth(const std::vector<DoaLabel>& labels);
  void SetObjects(const std::vector<ObjectInfo>& objects,
                  const std::map<int, Trajectory>& world_from_object);

  /// Writes the lists and metadata, then renames the folder into place.
  void Commit();

 private:
  void AddImage(const char* folder, std::vector<StampedPath>* list, double t_s, const cv::Mat& image);

  std::filesystem::path dir_;
  std::filesystem::path staging_;
  bool overwrite_ = false;
  bool committed_ = false;
  std::optional<SequenceInfo> info_;
  std::optional<Calibration> calibration_;
  std::vector<StampedPath> rgb_, depth_, masks_;
};

}  // namespace doaslam::dataset
