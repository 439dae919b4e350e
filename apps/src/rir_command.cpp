// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam rir`: one shoebox room impulse response per microphone, written as a float WAV.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/dataset/audio_io.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/rir.hpp"

namespace doaslam::apps {

namespace {

// 2^27 samples per microphone: 2.3 h at 16 kHz, 0.5 GiB of floats
constexpr double kMaxRirSamples = 134217728.0;

struct RirArgs {
  std::string room;
  std::string source;
  std::string mics;
  std::optional<double> t60_s;
  std::string beta;
  double fs_hz = 16000.0;
  double c_mps = 343.0;
  int samples = 0;
  int order = -1;
  bool no_highpass = false;
  std::string mic_type = "omni";
  int threads = 0;
  std::string output;
};

// "a,b,c" -> exactly `count` finite numbers; `option` names the flag in the error.
std::vector<double> ParseNumbers(const std::string& text, std::size_t count,
                                 const std::string& option) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw InputError(option + " '" + text + "': '" + item + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    throw InputError(option + " '" + text + "': expected " + std::to_string(count) +
                     " comma-separated values, got " + std::to_string(values.size()));
  }
  return values;
}

Eigen::Vector3d ParsePoint(const std::string& text, const std::string& option) {
  const auto v = ParseNumbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3Xd ParseMics(const std::string& text) {
  std::vector<Eigen::Vector3d> points;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) points.push_back(ParsePoint(item, "--mics"));
  if (points.empty()) throw InputError("--mics: at least one microphone X,Y,Z is needed");
  Eigen::Matrix3Xd mics(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    mics.col(static_cast<Eigen::Index>(i)) = points[i];
  return mics;
}

void RunRir(const RirArgs& args) {
  RequireOutputFiles({{"-o", args.output}});
  sim::ShoeboxRoom room{.size_m = ParsePoint(args.room, "--room"), .c_mps = args.c_mps};
  if (!(room.size_m.array() > 0.0).all()) {
    throw InputError("--room '" + args.room + "': every side must be > 0 m");
  }
  sim::RirOptions options{.fs_hz = args.fs_hz,
                          .num_samples = args.samples,
                          .max_order = args.order,
                          .mic_type = sim::ParseMicType(args.mic_type),
                          .highpass = !args.no_highpass,
                          .num_threads = args.threads > 0 ? args.threads : DefaultThreads()};
  if (args.t60_s) {
    room.beta = sim::SabineBetaFromT60(room.size_m, *args.t60_s, room.c_mps);
    // rir_generator: with a T60 the default length is T60 · fs
    if (options.num_samples == 0 && std::isfinite(args.fs_hz) && args.fs_hz > 0.0) {
      const double samples = *args.t60_s * args.fs_hz;
      if (!(samples <= kMaxRirSamples)) {
        throw InputError("--t60 " + Fmt("%g", *args.t60_s) + " s at --fs " + Fmt("%g", args.fs_hz) +
                         " Hz is a response of " + Fmt("%g", samples) + " samples; at most " +
                         Fmt("%g", kMaxRirSamples) + " (give --samples to cut it)");
      }
      options.num_samples = static_cast<int>(samples);
    }
  } else {
    const auto beta = ParseNumbers(args.beta, 6, "--beta");
    constexpr const char* kWalls[] = {"x=0", "x=Lx", "y=0", "y=Ly", "z=0", "z=Lz"};
    for (std::size_t w = 0; w < 6; ++w) {
      if (!(beta[w] >= 0.0 && beta[w] < 1.0)) {
        throw InputError("--beta '" + args.beta + "': coefficient " + std::to_string(w + 1) +
                         " (wall " + kWalls[w] + ") is " + Fmt("%g", beta[w]) +
                         "; expected 0 <= beta < 1");
      }
    }
    std::copy(beta.begin(), beta.end(), room.beta.begin());
  }
  const Eigen::MatrixXf rir =
      sim::ComputeRir(room, ParsePoint(args.source, "--source"), ParseMics(args.mics), options);
  dataset::WriteWav(args.output, AudioSignal{.sample_rate_hz = args.fs_hz, .samples = rir});
}

}  // namespace

void RegisterRirCommand(CLI::App& app) {
  auto args = std::make_shared<RirArgs>();
  auto* cmd = app.add_subcommand(
      "rir",
      "Shoebox room impulse responses (image-source method, Habets rir_generator definitions)");
  cmd->add_option("--room", args->room, "Room size LX,LY,LZ in metres")->required();
  cmd->add_option("--source", args->source, "Source position X,Y,Z in metres")->required();
  cmd->add_option("--mics", args->mics, "Microphone positions X,Y,Z[;X,Y,Z...] in metres")
      ->required();
  auto* t60 = cmd->add_option("--t60", args->t60_s,
                              "Reverberation time in seconds (Sabine -> uniform beta)");
  auto* beta = cmd->add_option("--beta", args->beta,
                               "Reflection coefficients of walls x=0,x=Lx,y=0,y=Ly,z=0,z=Lz");
  t60->excludes(beta);
  beta->excludes(t60);
  t60->check(Positive());
  // the 8 ms windowed sinc needs 2 taps: fs >= 250 Hz (ALGORITHMS.md §7.2)
  cmd->add_option("--fs", args->fs_hz, "Sample rate in Hz")
      ->capture_default_str()
      ->check(AtLeast(250));
  cmd->add_option("--c", args->c_mps, "Speed of sound in m/s")
      ->capture_default_str()
      ->check(Positive());
  cmd->add_option("--samples", args->samples, "RIR length in samples (default T60 * fs)")
      ->check(NonNegative());
  cmd->add_option("--order", args->order, "Maximum reflection order, -1 = all")
      ->capture_default_str()
      ->check(AtLeast(-1));
  cmd->add_flag("--no-highpass", args->no_highpass, "Skip the Allen-Berkley high-pass filter");
  cmd->add_option("--mic-type", args->mic_type,
                  "omni|cardioid|hypercardioid|subcardioid|bidirectional")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(NonNegative());
  cmd->add_option("-o,--output", args->output, "Output WAV (32-bit float, one channel per mic)")
      ->required();
  cmd->callback([args] {
    if (!args->t60_s && args->beta.empty()) {
      throw InputError("rir: give either --t60 S or --beta B1,B2,B3,B4,B5,B6");
    }
    RunRir(*args);
  });
}

}  // namespace doaslam::apps
