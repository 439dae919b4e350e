// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

namespace {

namespace fs = std::filesystem;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

void RequireFilesExist(const fs::path& dir, const std::string& list_name,
                       const std::vector<StampedPath>& list) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!Exists(dir / list[i].path)) {
      throw InputError((dir / list_name).string() + ": entry " + std::to_string(i + 1) +
                       " (t = " + detail::FormatExact(list[i].t_s) + ") names '" + list[i].path +
                       "', which does not exist");
    }
  }
}

void RequireSize(const cv::Mat& image, const PinholeCamera& camera, const fs::path& file,
                 const std::string& calibration_source) {
  if (image.cols != camera.width || image.rows != camera.height) {
    throw InputError("'" + file.string() + "' is " + std::to_string(image.cols) + "x" +
                     std::to_string(image.rows) + " but the calibration (" + calibration_source +
                     ") says " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
}

// A time span of a sequence's file, and the file it comes from when that is not the subject.
struct Span {
  double first_s = 0.0, last_s = 0.0;
  std::string from;
};

std::string ToString(const Span& span) {
  char text[96];
  std::snprintf(text, sizeof(text), "%.4f–%.4f s", span.first_s, span.last_s);
  return std::string(text) + (span.from.empty() ? "" : ", from " + span.from);
}

// Files that share no instant were stamped on different clocks: the DOA ground truth could score
// no estimate made from the audio (METRICS.md pairs their frames), audio outside the images gives
// them no sound zone.
void RequireOverlap(const std::string& subject, const Span& a, const std::string& other,
                    const Span& b) {
  if (a.last_s < b.first_s || a.first_s > b.last_s) {
    throw InputError(subject + " (" + ToString(a) + ") do not overlap " + other + " (" +
                     ToString(b) + "); expected timestamps of the same clock");
  }
}

Span AudioSpan(const AudioStamp& stamp, const WavInfo& header) {
  return {stamp.t_first_sample_s,
          stamp.t_first_sample_s + static_cast<double>(header.frames - 1) / header.sample_rate_hz,
          "audio.txt"};
}

// doa_groundtruth.txt's source_id is an object's id (FORMAT.md) when objects.yaml lists them
void RequireKnownSources(const fs::path& dir, const std::vector<DoaLabel>& labels,
                         const std::vector<ObjectInfo>& objects) {
  std::set<int> ids;
  for (const auto& object : objects) ids.insert(object.id);
  for (const auto& label : labels) {
    if (ids.count(label.source_id)) continue;
    std::string known;
    for (int id : ids) known += (known.empty() ? "" : ", ") + std::to_string(id);
    throw InputError((dir / "doa_groundtruth.txt").string() + ": source_id " +
                     std::to_string(label.source_id) + " (first at t = " +
                     detail::FormatExact(label.t_s) + " s) is no object of objects.yaml (ids " +
                     (known.empty() ? "none" : known) + ")");
  }
}

std::vector<double> Times(const std::vector<StampedPath>& list) {
  std::vector<double> t;
  t.reserve(list.size());
  for (const auto& e : list) t.push_back(e.t_s);
  return t;
}

}  // namespace

Sequence Sequence::Open(const fs::path& dir, const SequenceOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw IoError("'" + dir.string() + "' is not a sequence folder" +
                  (Exists(dir) ? " (it is a file)" : " (it does not exist)"));
  }
  Sequence seq;
  seq.dir_ = dir;

  // metadata and calibration
  if (Exists(dir / "sequence.yaml")) seq.info_ = ReadSequenceInfo(dir / "sequence.yaml");
  if (options.calibration) {
    seq.calibration_ = ReadCalibration(*options.calibration);
    seq.calibration_source_ = options.calibration->string();
  } else if (Exists(dir / "calibration.yaml")) {
    seq.calibration_ = ReadCalibration(dir / "calibration.yaml");
    seq.calibration_source_ = "calibration.yaml";
  } else {
    std::string note;
    seq.calibration_ = TumDefaultCalibration(dir, &note);
    seq.calibration_source_ = note;
    seq.warnings_.push_back(note);
  }

  // image lists and their association
  for (const char* required : {"rgb.txt", "depth.txt"}) {
    if (!Exists(dir / required)) {
      throw InputError("'" + dir.string() + "' has no " + required +
                       " (a sequence needs rgb.txt and depth.txt)");
    }
  }
  seq.rgb_ = ReadTumList(dir / "rgb.txt");
  seq.depth_ = ReadTumList(dir / "depth.txt");
  RequireFilesExist(dir, "rgb.txt", seq.rgb_);
  RequireFilesExist(dir, "depth.txt", seq.depth_);
  for (const auto& p : AssociateTimestamps(Times(seq.rgb_), Times(seq.depth_), options.association)) {
    seq.frames_.push_back({seq.rgb_[p.first].t_s, seq.depth_[p.second].t_s, seq.rgb_[p.first].path,
                           seq.depth_[p.second].path});
  }
  if (!seq.rgb_.empty()) {
    RequireSize(ReadRgb(dir / seq.rgb_.front().path), seq.calibration_.camera,
                dir / seq.rgb_.front().path, seq.calibration_source_);
  }
  if (!seq.depth_.empty()) {
    RequireSize(ReadUint16(dir / seq.depth_.front().path), seq.calibration_.camera,
                dir / seq.depth_.front().path, seq.calibration_source_);
  }
  if (Exists(dir / "mask.txt")) {
    seq.masks_ = ReadTumList(dir / "mask.txt");
    RequireFilesExist(dir, "mask.txt", seq.masks_);
  }

  // ground truth
  if (Exists(dir / "groundtruth.txt")) {
    seq.groundtruth_ = ReadTumTrajectory(dir / "groundtruth.txt");
    if (seq.groundtruth_->empty()) {
      throw InputError((dir / "groundtruth.txt").string() +
                       ": no poses (expected 'timestamp tx ty tz qx qy qz qw' lines; a sequence "
                       "without ground truth has no groundtruth.txt)");
    }
  }
  if (Exists(dir / "doa_groundtruth.txt")) {
    seq.doa_groundtruth_ = ReadDoaGroundTruth(dir / "doa_groundtruth.txt");
  }
  if (Exists(dir / "objects.yaml")) {
    seq.objects_ = ReadObjects(dir / "objects.yaml");
    for (const auto& object : seq.objects_) {
      const fs::path file = dir / "objects" / (std::to_string(object.id) + ".txt");
      if (!Exists(file)) {
        throw InputError((dir / "objects.yaml").string() + ": object " + std::to_string(object.id) +
                         " has no trajectory file '" + file.string() + "'");
      }
      seq.object_trajectories_[object.id] = ReadTumTrajectory(file);
    }
    if (seq.doa_groundtruth_) RequireKnownSources(dir, *seq.doa_groundtruth_, seq.objects_);
  }

  // audio header (samples are read on demand)
  const fs::path wav = dir / "audio.wav";
  if (Exists(wav)) {
    if (!Exists(dir / "audio.txt")) {
      throw InputError("'" + wav.string() + "' needs audio.txt (timestamp of the first sample)");
    }
    seq.audio_header_ = ProbeWav(wav);
    seq.audio_stamp_ = ReadAudioStamp(dir / "audio.txt");
    const auto& header = *seq.audio_header_;
    if (seq.audio_stamp_->sample_rate_hz != header.sample_rate_hz) {
      throw InputError((dir / "audio.txt").string() + ": sample_rate_hz " +
                       std::to_string(seq.audio_stamp_->sample_rate_hz) + " differs from " +
                       wav.string() + " (" + std::to_string(header.sample_rate_hz) + " Hz)");
    }
    const auto& cal = seq.calibration_;
    const int expected = cal.audio ? cal.audio->channels : (cal.array ? cal.array->NumMics() : 0);
    if (expected != 0 && header.channels != expected) {
      throw InputError("'" + wav.string() + "' has " + std::to_string(header.channels) +
                       " channels but the calibration (" + seq.calibration_source_ + ") says " +
                       std::to_string(expected));
    }
    if (cal.audio && cal.audio->sample_rate_hz != header.sample_rate_hz) {
      throw InputError("'" + wav.string() + "' is sampled at " +
                       std::to_string(header.sample_rate_hz) + " Hz but the calibration says " +
                       std::to_string(cal.audio->sample_rate_hz) + " Hz");
    }
    const Span audio = AudioSpan(*seq.audio_stamp_, header);
    if (seq.doa_groundtruth_ && !seq.doa_groundtruth_->empty()) {
      const auto& labels = *seq.doa_groundtruth_;
      RequireOverlap((dir / "doa_groundtruth.txt").string() + ": its frames",
                     {labels.front().t_s, labels.back().t_s, ""}, "audio.wav", audio);
    }
    if (!seq.rgb_.empty()) {
      RequireOverlap(wav.string() + ": its samples", audio, "the images",
                     {seq.rgb_.front().t_s, seq.rgb_.back().t_s, "rgb.txt"});
    }
  } else if (Exists(dir / "audio.txt")) {
    throw InputError("'" + (dir / "audio.txt").string() + "' exists but audio.wav does not");
  }
  return seq;
}

cv::Mat Sequence::LoadRgb(std::size_t frame) const {
  DOASLAM_ASSERT(frame < frames_.size(), "frame index out of range");
  const fs::path file = dir_ / frames_[frame].rgb_path;
  cv::Mat image = ReadRgb(file);
  RequireSize(image, calibration_.camera, file, calibration_source_);
  return image;
}

cv::Mat Sequence::LoadDepth_m(std::size_t frame) const {
  DOASLAM_ASSERT(frame < frames_.size(), "frame index out of range");
  const fs::path file = dir_ / frames_[frame].depth_path;
  const cv::Mat depth = ReadUint16(file);
  RequireSize(depth, calibration_.camera, file, calibration_source_);
  return DepthToMetres(depth, calibration_.depth_scale);
}

cv::Mat Sequence::LoadMaskNear(double t_s) const {
  const auto it = std::lower_bound(masks_.begin(), masks_.end(), t_s - 1e-3,
                                   [](const StampedPath& e, double t) { return e.t_s < t; });
  if (it == masks_.end() || std::abs(it->t_s - t_s) >= 1e-3) return {};
  const fs::path file = dir_ / it->path;
  cv::Mat ids = ReadUint16(file);
  RequireSize(ids, calibration_.camera, file, calibration_source_);
  return ids;
}

AudioSignal Sequence::LoadAudio(std::optional<double> sample_rate_hz) const {
  if (!HasAudio()) throw InputError("'" + dir_.string() + "' has no audio.wav");
  AudioSignal signal = ReadWav(dir_ / "audio.wav");
  return sample_rate_hz ? Resample(signal, *sample_rate_hz) : signal;
}

bool Sequence::Owns(const fs::path& path) const {
  // the files of docs/FORMAT.md's layout
  static constexpr const char* kFormatFiles[] = {
      "sequence.yaml", "calibration.yaml",    "rgb.txt",      "depth.txt", "groundtruth.txt", "audio.wav",
      "audio.txt",     "doa_groundtruth.txt", "objects.yaml", "mask.txt",  "scenario.yaml"};
  // symbolic links resolved as far as the path exists; lexically when the file system says no
  const auto resolved = [](const fs::path& q) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(q, ec);
    return ec || r.empty() ? fs::absolute(q).lexically_normal() : r;
  };
  const fs::path p = resolved(path), dir = resolved(dir_);
  if (p.parent_path() == dir && std::any_of(std::begin(kFormatFiles), std::end(kFormatFiles),
                                            [&](const char* name) { return p.filename() == name; })) {
    return true;
  }
  std::set<fs::path> folders{dir_ / "objects"};
  for (const auto* list : {&rgb_, &depth_, &masks_}) {
    for (const auto& entry : *list) folders.insert((dir_ / entry.path).parent_path());
  }
  return std::any_of(folders.begin(), folders.end(), [&](const fs::path& folder) {
    // p is the folder or lies below it
    const fs::path f = resolved(folder);
    return std::mismatch(f.begin(), f.end(), p.begin(), p.end()).first == f.end();
  });
}

}  // namespace doaslam::dataset
