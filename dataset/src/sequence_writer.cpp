// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/sequence_writer.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/error.hpp"

namespace doaslam::dataset {

namespace {

namespace fs = std::filesystem;

std::string FileStamp(double t_s) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6f", t_s);
  return buffer;
}

fs::path Sibling(const fs::path& dir, const std::string& suffix) {
  std::string name = ".";
  name += dir.filename().string();
  name += suffix;
  name += std::to_string(getpid());
  return dir.parent_path() / name;
}

}  // namespace

SequenceWriter::SequenceWriter(fs::path dir, bool overwrite)
    : dir_(fs::absolute(std::move(dir)).lexically_normal()), overwrite_(overwrite) {
  if (dir_.filename().empty()) dir_ = dir_.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir_.parent_path(), ec)) {
    throw IoError("cannot create '" + dir_.string() + "': the folder '" +
                  dir_.parent_path().string() + "' does not exist");
  }
  if (fs::exists(dir_, ec) && !overwrite_) {
    throw IoError("'" + dir_.string() + "' already exists; pass --force to overwrite it");
  }
  staging_ = Sibling(dir_, ".partial-");
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    throw IoError("cannot create '" + staging_.string() + "': " + ec.message());
  }
}

SequenceWriter::~SequenceWriter() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void SequenceWriter::SetCalibration(const Calibration& calibration) {
  calibration.Validate();
  calibration_ = calibration;
}

void SequenceWriter::AddImage(const char* folder, std::vector<StampedPath>* list, double t_s,
                              const cv::Mat& image) {
  if (!std::isfinite(t_s) || (!list->empty() && t_s <= list->back().t_s)) {
    throw InputError(std::string(folder) + " image at t = " + std::to_string(t_s) +
                     ": timestamps must be finite and strictly increasing");
  }
  const std::string rel = std::string(folder) + "/" + FileStamp(t_s) + ".png";
  if (!list->empty() && list->back().path == rel) {
    throw InputError(std::string(folder) + " images at t = " + std::to_string(list->back().t_s) +
                     " and " + std::to_string(t_s) + " are closer than 1 us");
  }
  if (list->empty()) fs::create_directories(staging_ / folder);
  WritePng(staging_ / rel, image);
  list->push_back({t_s, rel});
}

void SequenceWriter::AddRgb(double t_s, const cv::Mat& bgr8) {
  if (bgr8.type() != CV_8UC3) throw InputError("AddRgb: expected a CV_8UC3 image");
  AddImage("rgb", &rgb_, t_s, bgr8);
}

void SequenceWriter::AddDepth(double t_s, const cv::Mat& depth_units) {
  if (depth_units.type() != CV_16UC1) throw InputError("AddDepth: expected a CV_16UC1 image");
  AddImage("depth", &depth_, t_s, depth_units);
}

void SequenceWriter::AddMask(double t_s, const cv::Mat& instance_ids) {
  if (instance_ids.type() != CV_16UC1) throw InputError("AddMask: expected a CV_16UC1 image");
  AddImage("mask", &masks_, t_s, instance_ids);
}

void SequenceWriter::SetGroundTruth(const Trajectory& world_from_cam) {
  WriteTumTrajectory(staging_ / "groundtruth.txt", world_from_cam);
}

void SequenceWriter::SetAudio(const AudioSignal& signal, double t_first_sample_s) {
  WriteWav(staging_ / "audio.wav", signal);
  WriteAudioStamp(staging_ / "audio.txt", {t_first_sample_s, signal.sample_rate_hz});
}

void SequenceWriter::SetDoaGroundTruth(const std::vector<DoaLabel>& labels) {
  WriteDoaGroundTruth(staging_ / "doa_groundtruth.txt", labels);
}

void SequenceWriter::SetObjects(const std::vector<ObjectInfo>& objects,
                                const std::map<int, Trajectory>& world_from_object) {
  fs::create_directories(staging_ / "objects");
  for (const auto& object : objects) {
    const auto it = world_from_object.find(object.id);
    if (it == world_from_object.end()) {
      throw InputError("SetObjects: object " + std::to_string(object.id) + " has no trajectory");
    }
    WriteTumTrajectory(staging_ / "objects" / (std::to_string(object.id) + ".txt"), it->second);
  }
  WriteObjects(staging_ / "objects.yaml", objects);
}

void SequenceWriter::Commit() {
  DOASLAM_ASSERT(!committed_, "Commit() called twice");
  if (info_) WriteSequenceInfo(staging_ / "sequence.yaml", *info_);
  if (calibration_) WriteCalibration(staging_ / "calibration.yaml", *calibration_);
  WriteTumList(staging_ / "rgb.txt", "color images", rgb_);
  WriteTumList(staging_ / "depth.txt", "depth maps", depth_);
  if (!masks_.empty()) WriteTumList(staging_ / "mask.txt", "instance masks", masks_);

  // swap into place: an existing folder is moved aside first and removed only after the rename
  std::error_code ec;
  fs::path old;
  if (fs::exists(dir_, ec)) {
    DOASLAM_ASSERT(overwrite_, "existing folder without overwrite");
    old = Sibling(dir_, ".old-");
    fs::remove_all(old, ec);
    fs::rename(dir_, old, ec);
    if (ec) throw IoError("cannot move the existing '" + dir_.string() + "' aside: " + ec.message());
  }
  fs::rename(staging_, dir_, ec);
  if (ec) {
    const std::string why = ec.message();
    if (!old.empty()) fs::rename(old, dir_, ec);  // put the previous sequence back
    throw IoError("cannot rename '" + staging_.string() + "' to '" + dir_.string() + "': " + why);
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace doaslam::dataset
