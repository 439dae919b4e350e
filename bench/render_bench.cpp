// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// One rendered 640x480 RGB-D frame of the built-in `mo1` scenario (goal: >= 60 frames/s on one
// core), without and with the instance-mask pass. llvmpipe rasterises with one thread per core
// unless LP_NUM_THREADS says otherwise, so the program asks for one (an LP_NUM_THREADS already set
// wins).
#include <cstdlib>

#include <benchmark/benchmark.h>

#include "doaslam/dataset/scenario.hpp"
#include "doaslam/sim/renderer.hpp"
#include "doaslam/sim/scenario_motion.hpp"
#include "doaslam/sim/scene_model.hpp"

namespace {

// set before the first OSMesa context is made, which is when llvmpipe reads it
[[maybe_unused]] const bool kOneRasterThread = setenv("LP_NUM_THREADS", "1", 0) == 0;

void BM_RenderMo1(benchmark::State& state) {
  const bool with_mask = state.range(0) != 0;
  const doaslam::dataset::Scenario s = doaslam::dataset::BuiltinScenario("mo1");
  const doaslam::sim::ScenarioMotion motion = doaslam::sim::PlanScenarioMotion(s);
  doaslam::sim::Renderer renderer(doaslam::sim::BuildSceneModel(s));
  doaslam::sim::RenderedFrame frame;
  int k = 0;
  for (auto _ : state) {
    const double t = (k++ % 600) / s.camera.rate_hz;
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      renderer.SetBodyPose(i, motion.WorldFromRobot(i, t));
    renderer.SetCameraPose(motion.WorldFromCam(t));
    renderer.Render(&frame, with_mask);
    benchmark::DoNotOptimize(frame.depth_m.data);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                 (with_mask ? " rgb+depth+mask" : " rgb+depth"));
}
BENCHMARK(BM_RenderMo1)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
