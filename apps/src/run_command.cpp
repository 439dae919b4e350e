// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam run SEQ --method M`: one method of the family over a sequence: a TUM trajectory,
// per-frame statistics and, on request, the masks it used.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/dataset/doa_estimates.hpp"
#include "doaslam/dataset/doa_weights.hpp"
#include "doaslam/dataset/sequence.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/dataset/trajectory_io.hpp"
#include "doaslam/error.hpp"
#include "method_runner.hpp"
#include "progress_bar.hpp"

namespace doaslam::apps {

namespace {

struct RunArgs {
  std::string seq;
  std::string method = "vo";
  std::string output = "traj.txt";
  std::string stats;
  std::string calibration;
  std::string masks;
  std::string doa;
  std::optional<double> source_radius_m;
  std::string association = ToString(PipelineOptions{}.association);
  bool realtime = false;
  double max_speed_mps = vo::RgbdOdometryOptions{}.max_speed_mps;
  bool local_ba = false;
};

void PrintSummary(const RunOutput& out, const RunRequest& request) {
  const std::string method = request.method.Name();
  const StateCounts c = CountStates(out.frames);
  std::vector<double> ms;
  for (const auto& r : out.frames) {
    if (r.stats.total_ms > 0.0) ms.push_back(r.stats.total_ms);  // the odometry ran on it
  }
  const auto& t = out.timings;
  std::printf("%s: frames %zu, not initialised %zu, lost %zu, relocalised %zu, keyframes %zu",
              method.c_str(), out.frames.size(), c.not_initialised, c.lost, c.relocalised, c.keyframes);
  if (!ms.empty()) {
    std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
    const double median_ms = ms[ms.size() / 2];
    std::printf("; odometry median %.2f ms/frame (%.1f fps on one thread, without image decoding)",
                median_ms, 1000.0 / median_ms);
  }
  std::printf("; whole run %.1f frames/s\n", static_cast<double>(out.frames.size()) / t.wall_s);
  if (t.audio_duration_s > 0) {
    std::printf("doa: %zu frames, real-time factor %.4f (%.2f s of compute for %.2f s of audio)\n",
                t.doa_frames, t.doa_compute_s / t.audio_duration_s, t.doa_compute_s, t.audio_duration_s);
  }
  if (out.source_radius) {
    std::printf("zones: sounding robots' half-width %.2f m (%s)\n", out.source_radius->radius_m,
                out.source_radius->origin.c_str());
  }
  if (request.pipeline.realtime) std::printf("realtime: %zu of %zu images dropped\n", t.dropped, t.images);
  if (out.trajectory.empty()) {
    std::fprintf(stderr, "warning: no image got a pose, the trajectory is empty: the odometry never "
                         "initialised (methods with sound zones start %.1f s after the first audio "
                         "sample; otherwise the images had too few keypoints with depth)\n",
                 request.pipeline.doa_warmup_s);
  }
}

// A DOA file (--doa) for another sequence or on another clock would give no image a zone and the
// run would be vo's under another name: at least one DOA frame must fall within an image interval
// of the first and last image. A file without any frame (nothing was detected) only warns.
void CheckDoaCoversImages(const std::vector<DoaFrame>& doa, const dataset::Sequence& seq,
                          const std::string& file) {
  if (doa.empty()) {
    std::cerr << "warning: " << file << " holds no DOA frame: no image gets a zone\n";
    return;
  }
  std::vector<double> image_t_s;
  for (const auto& f : seq.Frames()) image_t_s.push_back(f.rgb_t_s);
  if (image_t_s.empty()) return;
  const double interval_s = ImageInterval_s(image_t_s);
  const double first_s = image_t_s.front() - interval_s, last_s = image_t_s.back() + interval_s;
  const bool any = std::any_of(doa.begin(), doa.end(),
                               [&](const DoaFrame& f) { return f.t_s >= first_s && f.t_s <= last_s; });
  if (!any) {
    throw InputError(file + ": its DOA frames (" + Fmt("%.3f", doa.front().t_s) + " to " +
                     Fmt("%.3f", doa.back().t_s) + " s) fall outside the images (" +
                     Fmt("%.3f", image_t_s.front()) + " to " + Fmt("%.3f", image_t_s.back()) +
                     " s): the DOA of another sequence, or timestamps not on the camera clock");
  }
}

MethodSpec ParseMethodOption(const std::string& name) {
  try {
    return ParseMethod(name);
  } catch (const InputError& e) {
    throw InputError(std::string("--method: ") + e.what());
  }
}

void Run(const RunArgs& args) {
  const MethodSpec method = ParseMethodOption(args.method);
  if (!(args.max_speed_mps >= 0.0 && std::isfinite(args.max_speed_mps))) {
    throw InputError("--max-speed " + Fmt("%g", args.max_speed_mps) +
                     ": expected a speed >= 0 m/s (0: no bound)");
  }
  dataset::SequenceOptions options;
  if (!args.calibration.empty()) options.calibration = args.calibration;
  const dataset::Sequence seq = dataset::Sequence::Open(args.seq, options);
  for (const auto& w : seq.Warnings()) std::cerr << w << "\n";
  RefuseOutputsInto(seq, {{"-o", args.output}, {"--stats", args.stats}, {"--masks", args.masks}});
  RequireOutputFiles({{"-o", args.output}, {"--stats", args.stats}});
  RunRequest request{.method = method, .masks_dir = args.masks, .source_radius_m = args.source_radius_m};
  request.pipeline.realtime = args.realtime;
  request.pipeline.odometry.max_speed_mps = args.max_speed_mps;
  request.pipeline.odometry.local_ba = args.local_ba;
  try {
    request.pipeline.association = ParseDoaAssociation(args.association);
  } catch (const InputError& e) {
    throw InputError(std::string("--association: ") + e.what());
  }
  if (!args.doa.empty() && !method.UsesDoa()) {
    throw InputError("--doa " + args.doa + ": method '" + method.Name() + "' uses no DOA (zone methods do: vo+doa, doaslam, doaslam+depth)");
  }
  if (!args.doa.empty()) {
    // a weight map keeps what the adaptive zones grow over; a doa.txt only the peaks
    if (!dataset::IsDoaWeightTable(args.doa)) {
      request.doa = DoaFramesFromEstimates(dataset::ReadDoaEstimates(args.doa));
    } else if (const auto& array = seq.GetCalibration().array) {
      request.doa = DoaFramesFromWeights(dataset::ReadDoaWeightTable(args.doa),
                                         MakeCandidateGrid(*array, request.pipeline.doa.grid),
                                         request.pipeline.doa.peaks, args.doa);
    }
    if (request.doa) CheckDoaCoversImages(*request.doa, seq, args.doa);
  }
  std::unique_ptr<ProgressBar> bar;
  const RunOutput out = RunOnSequence(seq, request, [&](std::size_t done, std::size_t total) {
    if (!bar) bar = std::make_unique<ProgressBar>(request.method.Name(), total);
    bar->Update(done);
  });
  bar.reset();
  dataset::WriteTumTrajectory(args.output, out.trajectory);
  if (!args.stats.empty()) dataset::WriteTextFile(args.stats, FrameStatsCsv(out));
  PrintSummary(out, request);
}

}  // namespace

void RegisterRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a method over a sequence and write its trajectory");
  cmd->add_option("SEQ", args->seq, "Sequence folder (doaslam format or plain TUM RGB-D)")->required();
  cmd->add_option("--method", args->method,
                  "vo, vo+doa, doaslam, doaslam+depth, vo+oracle, or vo+doa:<srp-phat|music|"
                  "normmusic|gcc-phat> (zone methods take any DOA localiser after ':'); a masked "
                  "method with '+confirmed' (doaslam+confirmed) still matches map points that "
                  "two keyframes confirmed inside its mask")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "TUM trajectory to write (camera-to-world)")
      ->capture_default_str();
  cmd->add_option("--stats", args->stats,
                  "CSV of per-frame state, counts, stage times, inliers on moving objects, zone "
                  "pixels, whether --realtime dropped the image, whether the mask hid the map "
                  "(mask_lifted: its keypoints matched too) and whether the pose found was "
                  "refused as faster than the camera can move (too_fast: lost)");
  cmd->add_option("--calibration", args->calibration, "calibration.yaml to use instead of the folder's")
      ->check(CLI::ExistingFile);
  cmd->add_option("--masks", args->masks, "Folder for the exclusion mask of every image (PNG; doaslam eval mask scores them)");
  cmd->add_option("--doa", args->doa, "DOA to use instead of running it on the audio: the weight map of `doaslam doa --sources robots --weights` (the same zones as a run on the audio) or a doa.txt (peaks only: zones do not grow over the weights)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--source-radius", args->source_radius_m,
                  "Half-width (m) of the sounding robots for doaslam's range-aware zones (default: "
                  "from objects.yaml, half the widest sounding footprint's diagonal, else 0.35)");
  cmd->add_option("--association", args->association,
                  "DOA frames of an image: 'union' of those in its interval, or the 'nearest' one")
      ->capture_default_str();
  cmd->add_flag("--realtime", args->realtime, "Replay at sensor rate and report dropped images");
  cmd->add_option("--max-speed", args->max_speed_mps,
                  "Fastest camera motion (m/s) a pose may imply since the last tracked one, plus "
                  "0.05 m; a pose farther away is refused and its image lost (0: no bound)")
      ->capture_default_str();
  cmd->add_flag("--local-ba", args->local_ba,
                "Bundle-adjust the window of keyframes and their points at every new keyframe "
                "(off by default: docs/ALGORITHMS.md 6.6)");
  cmd->callback([args] { Run(*args); });
}

}  // namespace doaslam::apps
