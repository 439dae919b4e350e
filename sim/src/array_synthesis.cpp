// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/array_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include "doaslam/audio/audio_signal.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/rir.hpp"
#include "doaslam/sim/trajectory_sampling.hpp"
#include "source_rendering.hpp"

namespace doaslam::sim {

namespace {

// Length covering every image of order ≤ K for any source and microphone in the room: along axis a
// an image of order o_a lies less than (o_a + 1)·L_a away, so |R| < max √Σ((o_a + 1)·L_a)².
int EarlySamples(const ShoeboxRoom& room, int max_order, double fs_hz, int sinc_taps) {
  double d_max_m = 0.0;
  for (int ox = 0; ox <= max_order; ++ox) {
    for (int oy = 0; ox + oy <= max_order; ++oy) {
      const int oz = max_order - ox - oy;
      const Eigen::Vector3d extent((ox + 1) * room.size_m.x(), (oy + 1) * room.size_m.y(),
                                   (oz + 1) * room.size_m.z());
      d_max_m = std::max(d_max_m, extent.norm());
    }
  }
  return static_cast<int>(std::ceil(d_max_m / room.c_mps * fs_hz)) + sinc_taps / 2 + 1;
}

// One unit of work: part of one source's direct path (output samples) or of one reflection pass
// (block indices) over [begin, end).
struct Task {
  std::size_t source;
  int pass;  // −1 = direct path, otherwise an index into the passes
  long begin;
  long end;
};

// The early (order 1..K, every block) and late (order > K, every late_update_s) passes.
std::vector<detail::ReflectionPass> Passes(const ShoeboxRoom& room, const SynthesisOptions& o) {
  std::vector<detail::ReflectionPass> passes;
  if (o.early_max_order >= 1) {
    passes.push_back(
        {.min_order = 1,
         .max_order = o.early_max_order,
         .rir_samples = EarlySamples(room, o.early_max_order, o.fs_hz, SincTaps(o.fs_hz)),
         .sinc_taps = 0,
         .hop = o.block_samples / 2,
         .hann = true});
  }
  if (o.late_reverb) {
    passes.push_back(
        {.min_order = o.early_max_order + 1,
         .max_order = -1,
         .rir_samples = o.late_samples > 0 ? o.late_samples : DefaultRirSamples(room, o.fs_hz),
         .sinc_taps = o.late_sinc_taps,
         .hop = std::max(1, static_cast<int>(std::lround(o.late_update_s * o.fs_hz))),
         .hann = false});
  }
  return passes;
}

// Every source's work cut into chunks of about kChunk_s of audio, so that workers stay balanced.
std::vector<Task> Tasks(std::size_t num_sources, const std::vector<detail::ReflectionPass>& passes,
                        long frames, double fs_hz) {
  constexpr double kChunk_s = 1.0;
  const long chunk = std::max(1L, static_cast<long>(kChunk_s * fs_hz));
  std::vector<Task> tasks;
  for (std::size_t s = 0; s < num_sources; ++s) {
    for (long n = 0; n < frames; n += chunk)
      tasks.push_back({s, -1, n, std::min(frames, n + chunk)});
    for (std::size_t p = 0; p < passes.size(); ++p) {
      const long hop = passes[p].hop;
      const long blocks_per_chunk = std::max(1L, chunk / hop);
      const long last = (frames + hop - 1) / hop;
      for (long b = -1; b < last; b += blocks_per_chunk) {
        tasks.push_back({s, static_cast<int>(p), b, std::min(last, b + blocks_per_chunk)});
      }
    }
  }
  return tasks;
}

}  // namespace

void SynthesisOptions::Validate() const {
  DOASLAM_CHECK_RANGE("SynthesisOptions", fs_hz, kMinSampleRate_hz, kMaxSampleRate_hz);
  DOASLAM_CHECK_OPTION("SynthesisOptions", block_samples,
                       block_samples >= 16 && block_samples <= (1 << 16) && block_samples % 2 == 0);
  // (2K+1)^3 images are re-imaged every block; order 20 is already 68921 of them
  DOASLAM_CHECK_RANGE("SynthesisOptions", early_max_order, 0, 20);
  DOASLAM_CHECK_OPTION("SynthesisOptions", late_update_s,
                       std::isfinite(late_update_s) && late_update_s * fs_hz >= 1.0);
  DOASLAM_CHECK_RANGE("SynthesisOptions", late_samples, 0, (1 << 24));
  DOASLAM_CHECK_OPTION("SynthesisOptions", late_sinc_taps,
                       late_sinc_taps == 0 || (late_sinc_taps >= 2 && late_sinc_taps <= 4096 &&
                                               late_sinc_taps % 2 == 0));
  DOASLAM_CHECK_OPTION("SynthesisOptions", direct_sinc_taps,
                       direct_sinc_taps >= 2 && direct_sinc_taps <= 4096 &&
                           direct_sinc_taps % 2 == 0);
  DOASLAM_CHECK_OPTION("SynthesisOptions", direct_knot_samples, direct_knot_samples >= 1);
  DOASLAM_CHECK_OPTION("SynthesisOptions", num_threads, num_threads >= 1);
  DOASLAM_CHECK_OPTION("SynthesisOptions", mic_azimuth_rad, std::isfinite(mic_azimuth_rad));
  DOASLAM_CHECK_OPTION("SynthesisOptions", mic_elevation_rad, std::isfinite(mic_elevation_rad));
}

void CheckInsideRoom(const ShoeboxRoom& room, const ArrayGeometry& array,
                     const Trajectory& world_from_array, const std::vector<SoundSource>& sources) {
  // the poses are the trajectories' knots and the room is convex, so the positions interpolated
  // between them are inside too; the message is built for the pose at fault only
  auto check = [&](const Eigen::Vector3d& p_m, const std::string& what, std::size_t k,
                   const Trajectory& trajectory) {
    if (IsInsideRoom(room, p_m)) return;
    CheckInsideRoom(room, p_m,
                    what + " at pose " + std::to_string(k) + " of its trajectory (t = " +
                        ::doaslam::detail::ValueToString(trajectory[k].t_s) + " s)");
  };
  for (std::size_t k = 0; k < world_from_array.size(); ++k) {
    for (int m = 0; m < array.NumMics(); ++m) {
      check(world_from_array[k].world_from_body * array.mic_positions_m.col(m),
            "microphone " + std::to_string(m), k, world_from_array);
    }
  }
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Trajectory& trajectory = sources[s].world_from_source;
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
      check(trajectory[k].world_from_body.translation(), "source " + std::to_string(s), k,
            trajectory);
    }
  }
}

AudioSignal SynthesizeArray(const ShoeboxRoom& room, const ArrayGeometry& array,
                            const Trajectory& world_from_array,
                            const std::vector<SoundSource>& sources, double t_start_s,
                            Eigen::Index num_frames, const SynthesisOptions& options) {
  // check every input at the boundary
  room.Validate();
  array.Validate();
  options.Validate();
  if (!std::isfinite(t_start_s)) {
    throw InputError("t_start_s = " + ::doaslam::detail::ValueToString(t_start_s) +
                     " is not finite");
  }
  if (num_frames < 0) {
    throw InputError("num_frames = " + std::to_string(num_frames) + "; violated: num_frames >= 0");
  }
  ValidateTrajectory(world_from_array, "array trajectory");
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const std::string name = "source " + std::to_string(s);
    ValidateTrajectory(sources[s].world_from_source, name + " trajectory");
    const Eigen::VectorXf& x = sources[s].signal;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x(i))) {
        throw InputError(name + " signal: sample " + std::to_string(i) + " is " +
                         ::doaslam::detail::ValueToString(x(i)));
      }
    }
  }

  CheckInsideRoom(room, array, world_from_array, sources);

  // tasks dealt round-robin to workers (deterministic for a given thread count), each worker with
  // its own accumulation buffer
  const int M = array.NumMics();
  const std::vector<detail::ReflectionPass> passes = Passes(room, options);
  const std::vector<Task> tasks =
      Tasks(sources.size(), passes, static_cast<long>(num_frames), options.fs_hz);
  const int workers =
      std::max(1, std::min<int>(options.num_threads, static_cast<int>(tasks.size())));
  std::vector<Eigen::MatrixXf> buffers(static_cast<std::size_t>(workers),
                                       Eigen::MatrixXf::Zero(M, num_frames));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  auto work = [&](int w) {
    try {
      for (std::size_t i = static_cast<std::size_t>(w); i < tasks.size();
           i += static_cast<std::size_t>(workers)) {
        const Task& task = tasks[i];
        const detail::SourceScene scene{room,      array,  world_from_array, sources[task.source],
                                        t_start_s, options};
        Eigen::MatrixXf& out = buffers[static_cast<std::size_t>(w)];
        if (task.pass < 0) {
          detail::AddDirectPath(scene, task.begin, task.end, out);
        } else {
          detail::AddReflections(scene, passes[static_cast<std::size_t>(task.pass)], task.begin,
                                 task.end, out);
        }
      }
    } catch (...) {
      errors[static_cast<std::size_t>(w)] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (auto& t : threads) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (std::size_t w = 1; w < buffers.size(); ++w) buffers[0] += buffers[w];

  AudioSignal signal{.sample_rate_hz = options.fs_hz, .samples = std::move(buffers[0])};
  if (options.highpass) {
    // the high-pass is linear and time-invariant, so it is applied once to the output
    Eigen::RowVectorXf row;
    for (int m = 0; m < M; ++m) {
      row = signal.samples.row(m);
      AllenBerkleyHighpass(options.fs_hz, row.data(), static_cast<int>(row.size()));
      signal.samples.row(m) = row;
    }
  }
  DOASLAM_ASSERT(signal.samples.allFinite(), "non-finite synthesised sample");
  return signal;
}

}  // namespace doaslam::sim
