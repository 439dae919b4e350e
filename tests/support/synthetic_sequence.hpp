// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// A small seeded sequence holding every file type of the format, for round-trip and error tests.
#pragma once

#include <filesystem>
#include <map>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/dataset/sequence_writer.hpp"
#include "doaslam/version.hpp"

namespace doaslam::testing {

struct SyntheticSequence {
  dataset::SequenceInfo info;
  dataset::Calibration calibration;
  std::vector<double> frame_t_s;
  std::vector<cv::Mat> rgb, depth, mask;
  Trajectory groundtruth;
  AudioSignal audio;
  double audio_start_s = 0.0;
  std::vector<dataset::DoaLabel> doa;
  std::vector<dataset::ObjectInfo> objects;
  std::map<int, Trajectory> object_poses;
};

inline Eigen::Isometry3d PoseAt(double t_s, double phase) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.3 * t_s + phase, Eigen::Vector3d(0.2, 1.0, 0.1).normalized())
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(std::sin(t_s + phase), 0.1 * t_s, 1.5);
  return pose;
}

/// `frames` colour/depth/mask frames at 30 Hz (depth 4 ms later), 7-channel float audio at 16 kHz,
/// two objects, DOA labels every 8 ms.
inline SyntheticSequence MakeSyntheticSequence(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  // images from their own generator: cv::randu would draw from OpenCV's process-wide RNG, whose
  // state depends on what ran before, so equal seeds would not give equal images
  cv::RNG image_rng(seed);
  SyntheticSequence s;
  s.info = {.name = "synthetic", .duration_s = frames / 30.0, .origin = dataset::Origin::kSimulated,
            .generator = dataset::Generator{.scenario = "unit-test", .seed = seed,
                                            .doaslam_version = kVersion}};
  s.calibration.camera = {.width = 64, .height = 48, .fx = 50.0, .fy = 50.0, .cx = 31.5, .cy = 23.5};
  s.calibration.audio = dataset::AudioFormat{.sample_rate_hz = 16000.0, .channels = 7};
  s.calibration.array = AzureKinectArray();
  for (int i = 0; i < frames; ++i) {
    const double t_s = 1000.0 + i / 30.0;
    s.frame_t_s.push_back(t_s);
    cv::Mat rgb(48, 64, CV_8UC3), depth(48, 64, CV_16UC1), mask(48, 64, CV_16UC1);
    image_rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
    image_rng.fill(depth, cv::RNG::UNIFORM, 0, 65536);
    mask.setTo(0);
    mask(cv::Rect(i, 10, 12, 20)).setTo(1);
    mask(cv::Rect(40, 5, 10, 10)).setTo(2);
    s.rgb.push_back(rgb);
    s.depth.push_back(depth);
    s.mask.push_back(mask);
    s.groundtruth.push_back({t_s, PoseAt(t_s, 0.0)});
  }
  s.audio_start_s = 999.9875;
  std::normal_distribution<float> noise(0.0f, 0.1f);
  s.audio.sample_rate_hz = 16000.0;
  s.audio.samples = Eigen::MatrixXf(7, frames * 16000 / 30);
  for (Eigen::Index k = 0; k < s.audio.samples.size(); ++k) s.audio.samples.data()[k] = noise(rng);
  for (int k = 0; k < frames * 125 / 30; ++k) {
    const double t_s = s.audio_start_s + 0.008 * k;
    s.doa.push_back({t_s, 1, -179.5 + 0.1 * k, 5.0, 2.5});
    if (k % 2 == 0) s.doa.push_back({t_s, 2, 180.0, -3.25, 1.0 + 0.01 * k});
  }
  s.objects = {{.id = 1, .kind = "spark-t", .size_m = {0.3, 0.25, 0.4}, .emits_sound = true},
               {.id = 2, .kind = "box", .size_m = {1.0, 1.0, 0.5}, .emits_sound = false}};
  for (const auto& o : s.objects) {
    for (double t_s : s.frame_t_s) s.object_poses[o.id].push_back({t_s, PoseAt(t_s, o.id)});
  }
  return s;
}

/// Writes `s` to `dir` through SequenceWriter (committing it).
inline void WriteSynthetic(const SyntheticSequence& s, const std::filesystem::path& dir,
                           bool overwrite = false) {
  dataset::SequenceWriter writer(dir, overwrite);
  writer.SetInfo(s.info);
  writer.SetCalibration(s.calibration);
  for (std::size_t i = 0; i < s.frame_t_s.size(); ++i) {
    writer.AddRgb(s.frame_t_s[i], s.rgb[i]);
    writer.AddDepth(s.frame_t_s[i] + 0.004, s.depth[i]);
    writer.AddMask(s.frame_t_s[i], s.mask[i]);
  }
  writer.SetGroundTruth(s.groundtruth);
  writer.SetAudio(s.audio, s.audio_start_s);
  writer.SetDoaGroundTruth(s.doa);
  writer.SetObjects(s.objects, s.object_poses);
  writer.Commit();
}

}  // namespace doaslam::testing
