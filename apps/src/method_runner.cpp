// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "method_runner.hpp"

#include "cli_util.hpp"
#include "mask_evaluation.hpp"
#include "sounding_objects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <numbers>
#include <set>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "doaslam/dataset/image_io.hpp"
#include "doaslam/error.hpp"

namespace doaslam::apps {

namespace {

// depth in metres must look like a room: a wrong depth scale shows in the median
void CheckInputs(const dataset::Sequence& seq) {
  if (seq.Frames().empty()) {
    throw InputError("sequence '" + seq.Dir().string() +
                     "' has no associated rgb/depth pairs (is depth.txt empty or missing?)");
  }
  // the images' sizes against the calibration: Sequence::Open checks the first, its loaders each one
  const cv::Mat depth = seq.LoadDepth_m(0);
  std::vector<float> valid;
  for (int v = 0; v < depth.rows; v += 4) {
    for (int u = 0; u < depth.cols; u += 4) {
      const float z = depth.at<float>(v, u);
      if (z > 0.f) valid.push_back(z);
    }
  }
  if (valid.empty()) {
    throw InputError("sequence '" + seq.Dir().string() + "': the first depth image (" +
                     seq.Frames()[0].depth_path + ") has no valid pixel");
  }
  std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2), valid.end());
  const double median_m = valid[valid.size() / 2];
  if (median_m > 20.0 || median_m < 0.05) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.4g", median_m);
    throw InputError("sequence '" + seq.Dir().string() + "': median depth of " +
                     seq.Frames()[0].depth_path + " is " + buffer +
                     " m, outside 0.05..20 m; check depth_scale in the calibration (" +
                     seq.CalibrationSource() + ")");
  }
}

cv::Mat DrawMask(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat out = bgr.clone();
  if (mask.empty()) return out;
  cv::Mat red(out.size(), CV_8UC3, cv::Scalar(0, 0, 255));
  cv::Mat blended;
  cv::addWeighted(out, 0.55, red, 0.45, 0.0, blended);
  blended.copyTo(out, mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(out, contours, -1, cv::Scalar(0, 0, 255), 2);
  return out;
}

// the robots' half-width for range-aware zones: the request's, the sequence's robots', or the
// pipeline's default (the paper also sized its zones per robot kind)
SourceRadius ChooseSourceRadius(const dataset::Sequence& seq, const RunRequest& request) {
  if (request.source_radius_m) {
    const double r = *request.source_radius_m;
    if (!(r > 0.0 && r <= 5.0)) {
      char buffer[96];
      std::snprintf(buffer, sizeof(buffer), "--source-radius %g: expected a half-width in (0, 5] m", r);
      throw InputError(buffer);
    }
    return {r, "--source-radius"};
  }
  if (const auto r = SoundingSourceRadius_m(seq.Objects())) {
    std::set<std::string> kinds;
    for (const auto& o : seq.Objects()) {
      if (o.emits_sound) kinds.insert(o.kind);
    }
    std::string names;
    for (const auto& k : kinds) names += (names.empty() ? "" : ", ") + k;
    return {*r, "objects.yaml: " + names};
  }
  return {request.pipeline.zones.source_radius_m, "default"};
}

// CheckInputs, and what `method` needs of `seq`: the array for DOA methods, and audio unless the
// DOA is given; masks for vo+oracle
void CheckMethodInputs(const dataset::Sequence& seq, const MethodSpec& method, bool doa_given) {
  CheckInputs(seq);
  if (method.mask == MaskSource::kOracle && seq.MaskList().empty()) {
    throw InputError("method vo+oracle needs ground-truth masks (mask.txt), and '" + seq.Dir().string() +
                     "' has none");
  }
  if (method.UsesDoa() && !seq.GetCalibration().array) {
    throw InputError("method '" + method.Name() + "' needs the microphone array: '" + seq.Dir().string() +
                     "' has no array block in its calibration");
  }
  if (method.UsesDoa() && !doa_given && !seq.HasAudio()) {
    throw InputError("method '" + method.Name() + "' needs audio, and '" + seq.Dir().string() +
                     "' has no audio.wav");
  }
}

}  // namespace

std::optional<double> SoundingSourceRadius_m(const std::vector<dataset::ObjectInfo>& objects) {
  std::optional<double> radius_m;
  for (const auto& o : objects) {
    const double r = 0.5 * std::hypot(o.size_m.x(), o.size_m.y());
    if (o.emits_sound && r > 0.0 && (!radius_m || r > *radius_m)) radius_m = r;
  }
  return radius_m;
}

RunOutput RunOnSequence(const dataset::Sequence& seq, const RunRequest& request,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto& cal = seq.GetCalibration();
  const MethodSpec& method = request.method;
  const auto& frames = seq.Frames();
  std::optional<SourceRadius> source_radius;
  if (method.mask == MaskSource::kAdaptiveZones || method.mask == MaskSource::kDepthZones) {
    source_radius = ChooseSourceRadius(seq, request);
  }
  CheckMethodInputs(seq, method, request.doa.has_value());
  std::optional<AudioSignal> audio;
  if (method.UsesDoa() && !request.doa) audio = seq.LoadAudio(request.pipeline.doa.stft.sample_rate_hz);
  if (!request.masks_dir.empty()) CreateOutputFolder(request.masks_dir, "--masks");

  std::vector<double> rgb_t_s;
  for (const auto& f : frames) rgb_t_s.push_back(f.rgb_t_s);
  const double interval_s = ImageInterval_s(rgb_t_s);
  const SoundingObjects sounding(seq, interval_s);  // for scoring the zones against the instance masks
  const bool score_zones = method.UsesDoa() && !seq.MaskList().empty() && sounding.Any();
  const bool has_masks = !seq.MaskList().empty();

  PipelineOptions options = request.pipeline;
  options.odometry.disparity_sigma_px = cal.depth_disparity_sigma_px;
  if (source_radius) options.zones.source_radius_m = source_radius->radius_m;
  RunOutput out;
  out.source_radius = source_radius;
  FusionPipeline pipeline(method, cal.camera, cal.cam_from_array, cal.array, options);
  if (score_zones) out.zones = eval::MaskScores{};
  std::optional<dataset::DoaWeightTableBuilder> weights;
  if (request.keep_weights && method.UsesDoa()) {
    weights.emplace(MakeCandidateGrid(*cal.array, request.pipeline.doa.grid).azimuth_rad);
  }
  const std::size_t sample_index = frames.size() / 2;
  // image k with the instance ids of its mask, decoded on another thread while the image before
  // it is tracked (a one-image look-ahead): PNG decoding then overlaps the odometry
  struct Decoded {
    RgbdInput in;
    cv::Mat ids;         // instance ids (CV_16U), when the sequence has masks
    cv::Mat moving_ids;  // ... without the objects that never move
  };
  // a parked object is static scene: not masked by the oracle, not counted as moving
  const std::set<int> static_ids = eval::StaticObjectIds(seq.ObjectTrajectories());
  const auto decode = [&seq, &frames, &static_ids, has_masks, oracle = method.mask == MaskSource::kOracle](std::size_t k) {
    Decoded d;
    d.in.t_s = frames[k].rgb_t_s;
    d.in.image = seq.LoadRgb(k);
    d.in.depth_m = seq.LoadDepth_m(k);
    if (has_masks) {
      d.ids = seq.LoadMaskNear(d.in.t_s);
      if (d.ids.empty() && oracle) {
        throw InputError((seq.Dir() / "mask.txt").string() + " lists no mask within 1 ms of the image " +
                         frames[k].rgb_path + " (t = " + Fmt("%.6f", d.in.t_s) + " s), which vo+oracle needs");
      }
      if (!d.ids.empty()) d.moving_ids = static_ids.empty() ? d.ids : eval::WithoutObjects(d.ids, static_ids);
      if (!d.ids.empty() && oracle) d.in.oracle_mask = d.moving_ids != 0;
    }
    return d;
  };
  std::size_t next = 0;
  std::future<Decoded> ahead;
  if (!frames.empty()) ahead = std::async(std::launch::async, decode, 0);
  cv::Mat ids, moving_ids;  // instance ids of the current image, all and the moving objects
  const auto next_image = [&](RgbdInput& in) {
        if (next >= frames.size()) return false;
        Decoded d = ahead.get();
        if (++next < frames.size()) ahead = std::async(std::launch::async, decode, next);
        in = std::move(d.in);
        ids = std::move(d.ids);
        moving_ids = std::move(d.moving_ids);
        return true;
      };
  const auto on_frame = [&](const RgbdInput& in, const PipelineFrame& f) {
        const std::size_t i = out.frames.size();
        out.frames.push_back(f.odometry);
        out.dropped.push_back(f.dropped);
        if (f.odometry.state != vo::TrackingState::kNotInitialised) {
          out.trajectory.push_back({in.t_s, f.odometry.world_from_cam});
        }
        std::optional<FrameTruth> truth;
        if (!ids.empty()) {
          truth.emplace();
          std::tie(truth->inliers_on_moving, truth->inliers_counted) =
              eval::CountOnMovingObjects(f.odometry.inlier_px, moving_ids);
          out.inliers_on_moving += truth->inliers_on_moving;
          out.inliers_counted += truth->inliers_counted;
          if (score_zones && !f.mask.empty()) {
            truth->zones.emplace().Add(f.mask, ids, sounding.At(in.t_s));
            out.zones->Add(*truth->zones);
          }
        }
        out.truth.push_back(std::move(truth));
        if (!request.masks_dir.empty() && !f.mask.empty()) {
          dataset::WritePng(std::filesystem::path(request.masks_dir) / MaskFileName(in.t_s), f.mask);
        }
        if (i == sample_index) out.sample_frame = DrawMask(in.image, f.mask);
        if (progress) progress(i + 1, frames.size());
      };
  const auto on_doa = [&](const DoaFrame& f) {
        AppendDoaEstimates(f, f.t_s, out.doa);
        if (weights) weights->Add(f.t_s, f.weights);
      };
  const double audio_start_s = seq.AudioStart() ? seq.AudioStart()->t_first_sample_s : 0.0;
  out.timings = request.doa
                    ? pipeline.RunWithDoa(*request.doa, audio_start_s, interval_s, next_image, on_frame)
                    : pipeline.Run(audio ? &*audio : nullptr, audio_start_s, interval_s, next_image,
                                   on_frame, on_doa);
  if (weights) out.weights = weights->Build();
  return out;
}

StateCounts CountStates(const std::vector<vo::FrameResult>& frames) {
  StateCounts c;
  for (const auto& f : frames) {
    c.lost += f.state == vo::TrackingState::kLost;
    c.relocalised += f.state == vo::TrackingState::kRelocalised;
    c.not_initialised += f.state == vo::TrackingState::kNotInitialised;
    c.keyframes += f.stats.keyframe;
    c.odometry_frames += f.stats.total_ms > 0.0;
  }
  return c;
}

std::string FrameStatsCsv(const RunOutput& output) {
  std::string csv = "frame,t_s,state,features,matched,inliers,local_points,keyframe,extract_ms,"
                    "track_ms,local_map_ms,mapping_ms,local_ba_ms,total_ms,inliers_on_moving,"
                    "sounding_px,sounding_px_masked,dropped,mask_lifted,too_fast\n";
  char line[400];
  for (std::size_t i = 0; i < output.frames.size(); ++i) {
    const auto& r = output.frames[i];
    const auto& s = r.stats;
    std::snprintf(line, sizeof(line), "%zu,%.6f,%s,%d,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,", i,
                  r.t_s, vo::ToString(r.state).c_str(), s.features, s.matched, s.inliers,
                  s.local_points, s.keyframe ? 1 : 0, s.extract_ms, s.track_ms, s.local_map_ms,
                  s.mapping_ms, s.local_ba_ms, s.total_ms);
    csv += line;
    const FrameTruth* truth = i < output.truth.size() && output.truth[i] ? &*output.truth[i] : nullptr;
    if (truth) csv += std::to_string(truth->inliers_on_moving);
    csv += ',';
    if (truth && truth->zones) {
      csv += std::to_string(truth->zones->truth_px) + ',' + std::to_string(truth->zones->intersection_px);
    } else {
      csv += ',';
    }
    csv += i < output.dropped.size() && output.dropped[i] ? ",1" : ",0";
    csv += s.mask_lifted ? ",1" : ",0";
    csv += s.too_fast ? ",1\n" : ",0\n";
  }
  return csv;
}

void AppendDoaEstimates(const DoaFrame& frame, double t_s, std::vector<dataset::DoaEstimate>& out) {
  for (const auto& p : frame.peaks) out.push_back({t_s, p.azimuth_rad * 180.0 / std::numbers::pi, p.weight});
}

std::vector<DoaFrame> DoaFramesFromEstimates(const std::vector<dataset::DoaEstimate>& estimates) {
  std::vector<DoaFrame> frames;
  for (const auto& e : estimates) {
    if (frames.empty() || frames.back().t_s != e.t_s) frames.push_back({.t_s = e.t_s});
    frames.back().peaks.push_back({e.azimuth_deg * std::numbers::pi / 180.0, e.weight});
  }
  return frames;
}

std::vector<DoaFrame> DoaFramesFromWeights(const dataset::DoaWeightTable& table, const CandidateGrid& grid,
                                           const PeakOptions& peaks, const std::filesystem::path& file) {
  const auto deg = [](double rad) { return rad * 180.0 / std::numbers::pi; };
  const auto n = static_cast<std::size_t>(grid.NumAzimuths());
  bool same = table.azimuth_deg.size() == n;
  for (std::size_t i = 0; same && i < n; ++i) {
    same = std::abs(table.azimuth_deg[i] - deg(grid.azimuth_rad[static_cast<Eigen::Index>(i)])) < 1e-4;
  }
  if (!same) {
    const auto range = [](std::size_t count, double first, double last) {
      char text[96];
      std::snprintf(text, sizeof(text), "%zu azimuths from %g to %g deg", count, first, last);
      return std::string(text);
    };
    throw InputError(file.string() + ": the weight map has " +
                     (table.azimuth_deg.empty() ? std::string("no azimuths")
                                                : range(table.azimuth_deg.size(), table.azimuth_deg.front(),
                                                        table.azimuth_deg.back())) +
                     "; the localiser's candidates are " +
                     range(n, deg(grid.azimuth_rad[0]), deg(grid.azimuth_rad[grid.NumAzimuths() - 1])));
  }
  std::vector<DoaFrame> frames(table.t_s.size());
  for (std::size_t j = 0; j < frames.size(); ++j) {
    frames[j].t_s = table.t_s[j];
    frames[j].weights = table.weights.col(static_cast<Eigen::Index>(j));
    PickPeaks(frames[j].weights, grid, peaks, frames[j].peaks);
  }
  return frames;
}

}  // namespace doaslam::apps
