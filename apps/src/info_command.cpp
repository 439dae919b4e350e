// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam info SEQ`: validate a sequence and print what it holds.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "progress_bar.hpp"
#include "doaslam/dataset/sequence.hpp"

namespace doaslam::apps {

namespace {

struct InfoArgs {
  std::string seq;
  std::string calibration;
  double max_diff_s = 0.02;
  bool images = false;
};

// Decodes every image a run reads (colour, depth and instance mask of each associated pair)
// through the sequence's loaders, which check each one's size; throws at the first bad one.
void CheckImages(const dataset::Sequence& seq) {
  const auto& frames = seq.Frames();
  std::size_t masks = 0;
  {
    ProgressBar bar("info: images", frames.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      seq.LoadRgb(k);
      seq.LoadDepth_m(k);
      masks += seq.LoadMaskNear(frames[k].rgb_t_s).empty() ? 0 : 1;
      bar.Update(k + 1);
    }
  }
  const auto& cam = seq.GetCalibration().camera;
  std::cout << "images        " << frames.size() << " rgb/depth pairs and " << masks
            << " masks decoded, all " << cam.width << "x" << cam.height << "\n";
}

void PrintSummary(const dataset::Sequence& seq, double max_diff_s) {
  std::ostream& out = std::cout;
  for (const auto& w : seq.Warnings()) std::cerr << w << "\n";
  const auto& rgb = seq.RgbList();
  const auto& cam = seq.GetCalibration().camera;
  out << "sequence      " << seq.Dir().string() << "\n";
  if (seq.Info()) {
    const auto& info = *seq.Info();
    out << "format        doaslam-sequence v" << dataset::SequenceInfo::kFormatVersion << ", "
        << dataset::ToString(info.origin) << (info.name.empty() ? "" : ", name '" + info.name + "'")
        << "\n";
    if (info.generator) {
      out << "generator     scenario " << info.generator->scenario << ", seed "
          << info.generator->seed << ", doaslam " << info.generator->doaslam_version << "\n";
    }
  } else {
    out << "format        TUM RGB-D folder (no sequence.yaml)\n";
  }
  out << "calibration   " << seq.CalibrationSource() << "\n";
  out << "camera        " << cam.width << "x" << cam.height << ", fx " << Fmt("%.3f", cam.fx)
      << " fy " << Fmt("%.3f", cam.fy) << " cx " << Fmt("%.3f", cam.cx) << " cy "
      << Fmt("%.3f", cam.cy) << (cam.HasDistortion() ? ", with distortion" : ", no distortion")
      << ", depth scale " << Fmt("%g", seq.GetCalibration().depth_scale) << ", disparity sigma "
      << Fmt("%g", seq.GetCalibration().depth_disparity_sigma_px) << " px\n";
  std::vector<double> rgb_t_s;
  for (const auto& e : rgb) rgb_t_s.push_back(e.t_s);
  const double dt = MedianInterval_s(rgb_t_s);
  out << "rgb frames    " << rgb.size();
  if (rgb.size() >= 2) {
    out << " over " << Fmt("%.3f", rgb.back().t_s - rgb.front().t_s) << " s at "
        << Fmt("%.2f", 1.0 / dt) << " Hz (median interval)";
  }
  out << "\ndepth frames  " << seq.DepthList().size() << "\n";
  out << "associated    " << seq.Frames().size() << " rgb/depth pairs (|dt| < " << Fmt("%g", max_diff_s)
      << " s, one-to-one)\n";
  if (seq.Frames().empty()) {
    std::cerr << "warning: no rgb/depth pair: run, leaderboard and bench need images (doa works "
                 "on the audio alone)\n";
  }
  if (seq.HasAudio()) {
    const auto& h = *seq.AudioHeader();
    out << "audio         " << h.channels << " channels at " << Fmt("%g", h.sample_rate_hz)
        << " Hz, " << Fmt("%.3f", static_cast<double>(h.frames) / h.sample_rate_hz)
        << " s, first sample at " << Fmt("%.6f", seq.AudioStart()->t_first_sample_s) << "\n";
  } else {
    out << "audio         none\n";
  }
  if (const auto& array = seq.GetCalibration().array) {
    out << "array         " << array->name << ", " << array->NumMics() << " microphones\n";
  }
  out << "ground truth  camera poses: "
      << (seq.GroundTruth() ? std::to_string(seq.GroundTruth()->size()) : std::string("no"))
      << "; doa labels: "
      << (seq.DoaGroundTruth() ? std::to_string(seq.DoaGroundTruth()->size()) : std::string("no"))
      << "; masks: " << (seq.MaskList().empty() ? std::string("no") : std::to_string(seq.MaskList().size()))
      << "\n";
  out << "objects       " << seq.Objects().size() << "\n";
  for (const auto& o : seq.Objects()) {
    out << "  id " << o.id << "  " << o.kind << "  size " << Fmt("%.2f", o.size_m.x()) << "x"
        << Fmt("%.2f", o.size_m.y()) << "x" << Fmt("%.2f", o.size_m.z()) << " m  "
        << (o.emits_sound ? "sounding" : "silent") << "  "
        << seq.ObjectTrajectories().at(o.id).size() << " poses\n";
  }
}

}  // namespace

void RegisterInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  auto* cmd = app.add_subcommand("info", "Validate a sequence folder and print a summary");
  cmd->add_option("SEQ", args->seq, "Sequence folder (doaslam format or plain TUM RGB-D)")->required();
  cmd->add_option("--calibration", args->calibration, "calibration.yaml to use instead of the folder's");
  cmd->add_option("--max-diff", args->max_diff_s, "rgb/depth association window in seconds")
      ->check(Positive());
  cmd->add_flag("--images", args->images,
                "Also decode every image a run reads and check its size (the summary reads the "
                "first of each list)");
  cmd->callback([args] {
    dataset::SequenceOptions options;
    options.association.max_difference_s = args->max_diff_s;
    if (!args->calibration.empty()) options.calibration = args->calibration;
    const dataset::Sequence seq = dataset::Sequence::Open(args->seq, options);
    PrintSummary(seq, args->max_diff_s);
    if (args->images) CheckImages(seq);
  });
}

}  // namespace doaslam::apps
