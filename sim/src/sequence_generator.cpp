// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/sequence_generator.hpp"

#include <cmath>
#include <future>
#include <map>

#include "doaslam/dataset/image_io.hpp"
#include "doaslam/dataset/sequence_writer.hpp"
#include "doaslam/dataset/text_file.hpp"
#include "doaslam/error.hpp"
#include "doaslam/sim/body_overlap.hpp"
#include "doaslam/sim/depth_noise.hpp"
#include "doaslam/sim/renderer.hpp"
#include "doaslam/sim/scenario_audio.hpp"
#include "doaslam/sim/scenario_motion.hpp"
#include "doaslam/version.hpp"

namespace doaslam::sim {

namespace {

void WriteScenarioCopy(const std::filesystem::path& file, const dataset::Scenario& s,
                       const std::string& note) {
  dataset::WriteTextFile(file, (note.empty() ? "" : "# " + note + "\n") + s.source_text);
}

}  // namespace

void GenerateOptions::Validate() const {
  DOASLAM_CHECK_OPTION("GenerateOptions", num_threads, num_threads >= 1);
  DOASLAM_CHECK_OPTION("GenerateOptions", scenario_note,
                       scenario_note.find('\n') == std::string::npos);
}

int NumFrames(const dataset::Scenario& s) {
  return std::max(1, static_cast<int>(std::floor(s.duration_s * s.camera.rate_hz + 1e-9)));
}

ScenarioMotion CheckScenario(const dataset::Scenario& s, bool audio,
                             const std::function<void(const std::string&)>& warning) {
  dataset::ValidateScenario(s);
  CheckSceneTextures(s);
  // a T60 the room cannot have fails here, before any frame is rendered
  if (audio) static_cast<void>(ScenarioRoom(s));
  ScenarioMotion motion = PlanScenarioMotion(s);
  if (audio) CheckArrayInsideRoom(s, motion);
  for (const auto& crossing : CheckBodiesApart(s, motion)) {
    if (warning) warning(crossing);
  }
  return motion;
}

void GenerateSequence(const dataset::Scenario& s, const std::filesystem::path& dir,
                      const GenerateOptions& options) {
  options.Validate();
  const ScenarioMotion motion = CheckScenario(s, options.audio, options.warning);
  dataset::SequenceWriter writer(dir, options.overwrite);
  // audio runs beside the renderer when there is a second thread (one shared clock, t = 0)
  auto audio_job = [&] { return SimulateScenarioAudio(s, motion, options.num_threads); };
  std::future<AudioSignal> audio;
  if (options.audio && options.num_threads > 1) audio = std::async(std::launch::async, audio_job);

  Renderer renderer(BuildSceneModel(s));
  const int num_frames = NumFrames(s);
  Trajectory world_from_cam;
  std::map<int, Trajectory> world_from_object;
  RenderedFrame frame;
  for (int k = 0; k < num_frames; ++k) {
    const double t = k / s.camera.rate_hz;
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const Eigen::Isometry3d pose = motion.WorldFromRobot(i, t);
      renderer.SetBodyPose(i, pose);
      world_from_object[static_cast<int>(i + 1)].push_back({t, pose});
    }
    renderer.SetCameraPose(motion.WorldFromCam(t));
    renderer.Render(&frame, true);
    writer.AddRgb(t, frame.bgr);
    const cv::Mat depth_m =
        s.camera.depth_noise
            ? AddDepthNoise(frame.depth_m, {.seed = s.seed * 1000003ULL + static_cast<unsigned>(k)})
            : frame.depth_m;
    writer.AddDepth(t, dataset::MetresToDepth(depth_m, s.camera.depth_scale));
    writer.AddMask(t, frame.instance_ids);
    world_from_cam.push_back({t, frame.world_from_cam});
    if (options.progress) options.progress(k + 1, num_frames);
  }

  // the rendered depth is exact up to the PNG's unit, and the optional noise (depth_noise.hpp)
  // quantises the disparity to 1/8 px: 0.25 px leaves room for the blur at depth edges
  dataset::Calibration calibration{.camera = renderer.Intrinsics(),
                                   .depth_scale = s.camera.depth_scale,
                                   .depth_disparity_sigma_px = 0.25,
                                   .array = AzureKinectArray(),
                                   .cam_from_array = s.rig.cam_from_array};
  if (options.audio) {
    calibration.audio = dataset::AudioFormat{.sample_rate_hz = s.audio.sample_rate_hz,
                                             .channels = calibration.array->NumMics()};
    writer.SetAudio(audio.valid() ? audio.get() : audio_job(), 0.0);
    writer.SetDoaGroundTruth(ScenarioDoaGroundTruth(s, motion));
  }
  writer.SetCalibration(calibration);
  writer.SetGroundTruth(world_from_cam);
  std::vector<dataset::ObjectInfo> objects;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const auto& r = s.robots[i];
    objects.push_back({.id = static_cast<int>(i + 1),
                       .kind = dataset::ToString(r.model),
                       .size_m = r.size_m,
                       .emits_sound = r.sound != dataset::SoundProfile::kSilent});
  }
  if (!objects.empty()) writer.SetObjects(objects, world_from_object);
  writer.SetInfo(
      {.name = s.name,
       .duration_s = s.duration_s,
       .origin = dataset::Origin::kSimulated,
       .generator = dataset::Generator{
           .scenario = options.scenario_label.empty() ? s.source_name : options.scenario_label,
           .seed = s.seed,
           .doaslam_version = kVersion}});
  WriteScenarioCopy(writer.StagingDir() / "scenario.yaml", s, options.scenario_note);
  writer.Commit();
}

}  // namespace doaslam::sim
