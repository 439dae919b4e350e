// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <thread>

#include "doaslam/error.hpp"
#include "doaslam/fusion/doa_frame_queue.hpp"

namespace doaslam {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void SleepUntil(Clock::time_point start, double offset_s) {
  std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(offset_s)));
}

}  // namespace

DoaOptions RobotNoiseDoaOptions() {
  DoaOptions options;
  options.dprtf.speech_threshold = 1.2;
  options.dprtf.noise_threshold = 1.0;
  options.cgmm.update = CgmmUpdate::kBinRecursiveEm;
  return options;
}

void PipelineOptions::Validate() const {
  doa.Validate();
  zones.Validate();
  odometry.Validate();
  constexpr const char* kOwner = "PipelineOptions";
  DOASLAM_CHECK_OPTION(kOwner, fixed_half_width_deg, fixed_half_width_deg > 0 && fixed_half_width_deg <= 90);
  DOASLAM_CHECK_OPTION(kOwner, audio_chunk_samples, audio_chunk_samples > 0);
  DOASLAM_CHECK_RANGE(kOwner, queue_frames, 2, 65536);
  DOASLAM_CHECK_RANGE(kOwner, doa_warmup_s, 0, 60);
}

FusionPipeline::FusionPipeline(const MethodSpec& method, const PinholeCamera& camera,
                               const Eigen::Isometry3d& cam_from_array,
                               const std::optional<ArrayGeometry>& array, const PipelineOptions& options)
    : method_(method), camera_(camera), cam_from_array_(cam_from_array), array_(array), options_(options) {
  options_.doa.method = method.doa;
  options_.zones.zones.adaptive = method.mask != MaskSource::kFixedZones;
  if (method.mask == MaskSource::kFixedZones) {
    // the paper's fixed baseline: one width for every zone, whatever the range or the coverage
    options_.zones.zones.min_half_width_deg = options_.fixed_half_width_deg;
    options_.zones.zones.max_half_width_deg =
        std::max(options_.zones.zones.max_half_width_deg, options_.fixed_half_width_deg);
    options_.zones.source_radius_m = 0.0;
    options_.zones.max_band_fraction = 1.0;
  }
  options_.zones.depth_refined = method.mask == MaskSource::kDepthZones;
  options_.odometry.masked_keypoints =
      method.confirmed ? vo::MaskedKeypoints::kFlag : vo::MaskedKeypoints::kDrop;
  options_.Validate();
  camera_.Validate();
  if (method.UsesDoa() && !array_) {
    throw InputError("method '" + method.Name() + "' needs a microphone array in the calibration");
  }
}

PipelineTimings FusionPipeline::Run(const AudioSignal* audio, double audio_start_s, double image_interval_s,
                                    const std::function<bool(RgbdInput&)>& next_image,
                                    const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame,
                                    const std::function<void(const DoaFrame&)>& on_doa) {
  return Execute(audio, audio_start_s, nullptr, image_interval_s, next_image, on_frame, on_doa);
}

PipelineTimings FusionPipeline::RunWithDoa(const std::vector<DoaFrame>& doa_frames, double audio_start_s,
                                           double image_interval_s,
                                           const std::function<bool(RgbdInput&)>& next_image,
                                           const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame) {
  return Execute(nullptr, audio_start_s, &doa_frames, image_interval_s, next_image, on_frame, {});
}

PipelineTimings FusionPipeline::Execute(const AudioSignal* audio, double audio_start_s,
                                        const std::vector<DoaFrame>* doa_frames, double image_interval_s,
                                        const std::function<bool(RgbdInput&)>& next_image,
                                        const std::function<void(const RgbdInput&, const PipelineFrame&)>& on_frame,
                                        const std::function<void(const DoaFrame&)>& on_doa) {
  if (!(image_interval_s > 0.0)) {
    throw InputError("image_interval_s must be > 0, got " + std::to_string(image_interval_s));
  }
  const bool uses_doa = method_.UsesDoa();
  std::unique_ptr<DoaLocalizer> localizer;
  const auto grid = uses_doa ? MakeCandidateGrid(*array_, options_.doa.grid) : CandidateGrid{};
  if (uses_doa && !doa_frames) {
    if (!audio || audio->NumFrames() == 0) {
      throw InputError("method '" + method_.Name() + "' needs audio, and the sequence has none");
    }
    if (audio->sample_rate_hz != options_.doa.stft.sample_rate_hz) {
      throw InputError("audio at " + std::to_string(audio->sample_rate_hz) + " Hz; the localiser runs at " +
                       std::to_string(options_.doa.stft.sample_rate_hz) + " Hz (resample it first)");
    }
    localizer = MakeDoaLocalizer(*array_, options_.doa);
  }
  // everything that can throw on bad options is built before the audio thread starts
  vo::RgbdOdometry odometry(camera_, options_.odometry);
  const ZoneMasker masker(AzimuthProjector(camera_, cam_from_array_),
                          uses_doa ? grid.azimuth_rad : Eigen::VectorXd::Zero(2),
                          options_.zones);
  RgbdInput input;
  bool have_image = next_image(input);
  // the sensor clock's origin for --realtime: whichever of audio and camera starts first
  const double origin_s = uses_doa && have_image ? std::min(audio_start_s, input.t_s)
                          : have_image           ? input.t_s
                                                 : audio_start_s;
  // the audio of an image's interval ends half an interval after its timestamp, and reaches the
  // localiser one chunk later (live audio comes in chunks); precomputed DOA is there at once
  const double audio_latency_s =
      uses_doa && !doa_frames ? 0.5 * image_interval_s + options_.audio_chunk_samples / audio->sample_rate_hz : 0.0;
  PipelineTimings timings;
  const auto start = Clock::now();

  // audio thread: localiser over the recording, frames into the bounded queue
  const int num_azimuths = options_.doa.grid.num_azimuths;
  DoaFrameQueue queue(options_.queue_frames, num_azimuths, std::max(options_.doa.peaks.max_peaks, 8));
  std::exception_ptr audio_error;
  std::thread audio_thread;
  if (uses_doa && doa_frames) {
    // precomputed frames: peaks only become weights of their nearest candidates
    audio_thread = std::thread([&] {
      DoaFrame frame;
      for (const auto& f : *doa_frames) {
        frame.t_s = f.t_s;
        frame.peaks = f.peaks;
        frame.weights = f.weights.size() == num_azimuths ? f.weights : Eigen::VectorXf::Zero(num_azimuths);
        if (f.weights.size() != num_azimuths) {
          for (const auto& p : f.peaks) frame.weights(grid.NearestIndex(p.azimuth_rad)) = static_cast<float>(p.weight);
        }
        if (!queue.Push(frame, 0.0)) break;
      }
      queue.ProducerDone();
    });
  } else if (uses_doa) {
    timings.audio_duration_s = audio->Duration_s();
    audio_thread = std::thread([&] {
      try {
        const Eigen::Index n = audio->NumFrames(), chunk = options_.audio_chunk_samples;
        for (Eigen::Index first = 0; first < n; first += chunk) {
          const Eigen::Index count = std::min(chunk, n - first);
          if (options_.realtime) {
            SleepUntil(start, audio_start_s - origin_s + static_cast<double>(first + count) / audio->sample_rate_hz);
          }
          bool open = true;
          Clock::duration waiting{};  // time blocked on a full queue is not DOA compute
          const auto t0 = Clock::now();
          localizer->Push(audio->samples.middleCols(first, count), [&](const DoaFrame& frame) {
            const auto w0 = Clock::now();
            open = open && queue.Push(frame, audio_start_s);
            waiting += Clock::now() - w0;
          });
          timings.doa_compute_s += Seconds(Clock::now() - t0 - waiting);
          if (!open) break;
        }
      } catch (...) {
        audio_error = std::current_exception();
      }
      queue.ProducerDone();
    });
  }

  // vision thread (this one): DOA frames of each image -> mask -> odometry
  std::deque<DoaFrame> history;
  DoaFrame incoming;
  bool audio_done = !uses_doa;
  // the pose a dropped image reports: the last one the odometry gave
  Eigen::Isometry3d last_world_from_cam = Eigen::Isometry3d::Identity();
  vo::TrackingState last_state = vo::TrackingState::kNotInitialised;
  try {
    for (; have_image; have_image = next_image(input)) {
      ++timings.images;
      PipelineFrame out;
      if (options_.realtime) {
        // an image is due once the audio of its interval has arrived (audio_latency_s after its
        // timestamp); one the vision thread reaches an interval later than that is dropped
        const double due_s = input.t_s - origin_s + audio_latency_s;
        const double now_s = Seconds(Clock::now() - start);
        if (now_s > due_s + image_interval_s) {
          ++timings.dropped;
          out.odometry.t_s = input.t_s;
          out.odometry.world_from_cam = last_world_from_cam;
          out.odometry.state = last_state;
          out.dropped = true;
          on_frame(input, out);
          continue;
        }
        SleepUntil(start, due_s);
      }
      if (uses_doa) {
        // collect DOA frames up to the end of this image's interval
        const double horizon_s = input.t_s + 0.5 * image_interval_s;
        while (!audio_done && (history.empty() || history.back().t_s < horizon_s)) {
          if (!queue.Pop(incoming)) {
            // the producer is done: it wrote audio_error before saying so
            if (audio_error) std::rethrow_exception(audio_error);
            audio_done = true;
            break;
          }
          ++timings.doa_frames;
          if (on_doa) on_doa(incoming);
          history.push_back(incoming);
        }
        while (!history.empty() && history.front().t_s < input.t_s - 2.0 * image_interval_s) history.pop_front();
        std::vector<double> times;
        for (const auto& f : history) times.push_back(f.t_s);
        std::vector<const DoaFrame*> frames;
        for (std::size_t i : SelectDoaFrames(times, input.t_s, image_interval_s, options_.association)) {
          frames.push_back(&history[i]);
        }
        const auto m0 = Clock::now();
        auto zones = masker.Compute(frames, input.depth_m);
        out.zones = std::move(zones.zones);
        out.mask = std::move(zones.mask);
        timings.mask_compute_s += Seconds(Clock::now() - m0);
      } else if (method_.mask == MaskSource::kOracle) {
        if (input.oracle_mask.empty()) throw InputError("vo+oracle needs a ground-truth mask for every image");
        out.mask = input.oracle_mask;
      }
      if (uses_doa && input.t_s < audio_start_s + options_.doa_warmup_s) {
        out.odometry.t_s = input.t_s;
        out.odometry.state = vo::TrackingState::kNotInitialised;
      } else {
        const auto t0 = Clock::now();
        out.odometry = odometry.Track(input.image, input.depth_m, input.t_s, out.mask);
        timings.vo_compute_s += Seconds(Clock::now() - t0);
      }
      last_world_from_cam = out.odometry.world_from_cam;
      last_state = out.odometry.state;
      on_frame(input, out);
    }
    // drain the remaining DOA frames so on_doa sees the whole recording
    while (uses_doa && !audio_done && queue.Pop(incoming)) {
      ++timings.doa_frames;
      if (on_doa) on_doa(incoming);
    }
  } catch (...) {
    queue.ConsumerClosed();
    if (audio_thread.joinable()) audio_thread.join();
    throw;
  }
  queue.ConsumerClosed();
  if (audio_thread.joinable()) audio_thread.join();
  if (audio_error) std::rethrow_exception(audio_error);
  timings.wall_s = Seconds(Clock::now() - start);
  return timings;
}

}  // namespace doaslam
