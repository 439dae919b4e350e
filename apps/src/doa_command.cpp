// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam doa SEQ | --wav FILE.wav [--geometry GEOMETRY.yaml] [--sources speech|robots]`: online
// DOA over a recording.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/dataset/calibration.hpp"
#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_weights.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/doa/make_localizer.hpp"
#include "doaslam/error.hpp"
#include "doaslam/fusion/pipeline.hpp"
#include "method_runner.hpp"

namespace doaslam::apps {

namespace {

struct DoaArgs {
  std::string seq;
  std::string wav;
  std::string geometry;
  std::string method = "dprtf";
  std::string bins;
  std::string output = "doa.txt";
  std::string weights;
  std::string sources = "speech";
  std::string update;  // CGMM weight update of dprtf; empty: the one --sources implies
};

// "LO:HI", 0-based inclusive STFT bins.
void ParseBins(const std::string& text, StftOptions& stft) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    std::size_t used_lo = 0, used_hi = 0;
    const std::string lo = text.substr(0, colon), hi = text.substr(colon + 1);
    stft.first_bin = std::stoi(lo, &used_lo);
    stft.last_bin = std::stoi(hi, &used_hi);
    if (used_lo != lo.size() || used_hi != hi.size()) throw std::invalid_argument("trailing");
  } catch (const std::logic_error&) {
    throw InputError("--bins '" + text + "': expected LO:HI, 0-based bins such as 1:63");
  }
  if (stft.first_bin < 1 || stft.last_bin < stft.first_bin ||
      stft.last_bin >= stft.frame_samples / 2) {
    throw InputError("--bins " + text + ": need 1 <= LO <= HI <= " +
                     std::to_string(stft.frame_samples / 2 - 1) + " (never DC or Nyquist)");
  }
}

struct Recording {
  AudioSignal audio;
  ArrayGeometry array;
  double t_first_sample_s = 0.0;
  std::string source;
};

Recording LoadRecording(const DoaArgs& args, double rate_hz) {
  Recording rec;
  if (!args.seq.empty()) {
    if (!args.geometry.empty()) {
      throw InputError("--geometry " + args.geometry + ": a sequence's calibration.yaml gives the array; --geometry is for --wav");
    }
    const auto seq = dataset::Sequence::Open(args.seq);
    RefuseOutputsInto(seq, {{"-o", args.output}, {"--weights", args.weights}});
    if (!seq.HasAudio()) throw InputError("sequence '" + args.seq + "' has no audio (audio.wav)");
    rec.array = seq.GetCalibration().array.value_or(AzureKinectArray());
    if (!seq.GetCalibration().array) {
      std::cerr << "doaslam doa: calibration has no array block; using the built-in azure-kinect\n";
    }
    rec.audio = seq.LoadAudio(rate_hz);
    rec.t_first_sample_s = seq.AudioStart()->t_first_sample_s;
    rec.source = args.seq;
  } else {
    rec.array = args.geometry.empty() || args.geometry == "azure-kinect"
                    ? AzureKinectArray()
                    : dataset::ReadArrayGeometry(args.geometry);
    rec.audio = dataset::ReadWav(args.wav);
    if (rec.audio.NumFrames() == 0) throw InputError("'" + args.wav + "' holds no samples");
    if (rec.audio.sample_rate_hz != rate_hz) rec.audio = Resample(rec.audio, rate_hz);
    rec.source = args.wav;
  }
  if (rec.audio.NumChannels() != rec.array.NumMics()) {
    throw InputError("'" + rec.source + "' has " + std::to_string(rec.audio.NumChannels()) +
                     " channels but the geometry '" + rec.array.name + "' has " +
                     std::to_string(rec.array.NumMics()) + " microphones");
  }
  return rec;
}

void RunDoa(const DoaArgs& args) {
  if (args.seq.empty() == args.wav.empty()) {
    throw InputError("give either a sequence folder SEQ or --wav FILE.wav");
  }
  RequireOutputFiles({{"-o", args.output}, {"--weights", args.weights}});
  if (args.sources != "speech" && args.sources != "robots") {
    throw InputError("--sources '" + args.sources + "': expected speech or robots");
  }
  // robots: the bin-classification thresholds of `doaslam run` for stationary motor noise
  DoaOptions options = args.sources == "robots" ? RobotNoiseDoaOptions() : DoaOptions{};
  options.method = ParseDoaMethod(args.method);
  if (!args.update.empty()) {
    try {
      options.cgmm.update = ParseCgmmUpdate(args.update);
    } catch (const InputError& e) {
      throw InputError(std::string("--update: ") + e.what());
    }
  }
  if (!args.bins.empty()) ParseBins(args.bins, options.stft);
  const Recording rec = LoadRecording(args, options.stft.sample_rate_hz);
  auto localizer = MakeDoaLocalizer(rec.array, options);

  std::vector<dataset::DoaEstimate> estimates;
  const bool want_weights = !args.weights.empty();
  dataset::DoaWeightTableBuilder weights(localizer->Grid().azimuth_rad);
  long long frames = 0, detections = 0;
  const auto on_frame = [&](const DoaFrame& frame) {
    const double t_s = rec.t_first_sample_s + frame.t_s;
    AppendDoaEstimates(frame, t_s, estimates);
    if (want_weights) weights.Add(t_s, frame.weights);
    ++frames;
    detections += static_cast<long long>(frame.peaks.size());
  };
  // stream in 0.1 s blocks, as a live capture would deliver them
  const auto block_samples = static_cast<Eigen::Index>(std::lround(0.1 * rec.audio.sample_rate_hz));
  for (Eigen::Index j = 0; j < rec.audio.NumFrames(); j += block_samples) {
    localizer->Push(rec.audio.samples.middleCols(j, std::min(block_samples, rec.audio.NumFrames() - j)),
                    on_frame);
  }
  dataset::WriteDoaEstimates(args.output, estimates);
  if (want_weights) dataset::WriteDoaWeightTable(args.weights, weights.Build());
  std::cout << ToString(options.method) << ": " << frames << " frames, " << detections
            << " detections over " << Fmt("%.2f", rec.audio.Duration_s()) << " s -> " << args.output
            << "\n";
}

}  // namespace

void RegisterDoaCommand(CLI::App& app) {
  auto args = std::make_shared<DoaArgs>();
  auto* cmd =
      app.add_subcommand("doa", "Online multi-source direction of arrival over a recording");
  cmd->add_option("SEQ", args->seq,
                  "Sequence folder with audio.wav, audio.txt and calibration.yaml");
  cmd->add_option("--wav", args->wav, "Multichannel WAV to localise instead of a sequence");
  cmd->add_option("--geometry", args->geometry,
                  "YAML file with the array: block (default: built-in azure-kinect)");
  cmd->add_option("--method", args->method, "dprtf | srp-phat | music | normmusic | gcc-phat")
      ->capture_default_str();
  cmd->add_option("--bins", args->bins, "STFT band LO:HI, 0-based inclusive (default 1:63)");
  cmd->add_option("-o,--output", args->output, "Detections: 'timestamp_s azimuth_deg weight' lines")
      ->capture_default_str();
  cmd->add_option("--weights", args->weights, "CSV of the full weight map per frame (exact; `doaslam run --doa` reuses it)");
  cmd->add_option("--sources", args->sources,
                  "speech (talkers who pause) | robots (stationary motor noise, as doaslam run)")
      ->capture_default_str();
  cmd->add_option("--update", args->update,
                  "CGMM weight update of dprtf: eg | recursive-em | bin-em (default: eg for speech, "
                  "bin-em for robots)");
  cmd->callback([args] { RunDoa(*args); });
}

}  // namespace doaslam::apps
