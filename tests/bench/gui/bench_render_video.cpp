// SPDX-License-Identifier: GPL-3.0-or-later
// `posturelab-cli render`'s work on the paper scene (8 s, feedforward) at the default
// 1280×720, 30 fps, real time: 241 frames drawn by the workspace painter and encoded (issue 25:
// ≤ 2 s on one core). Counters are the calling thread's CPU time (the encoders run with one
// thread, in it), so other processes on the shared machine do not count:
//   cpu_seconds   the whole file (frames drawn, converted, encoded, written);
//   frame_ms      cpu_seconds per frame.
// BM_RenderVideo/0 is .mp4 (H.264), /1 .webm (VP9), /2 the frames drawn as .png once (no
// encoder: what drawing costs alone is the /0 figure minus the encoding).
#include <benchmark/benchmark.h>

#include <QTemporaryDir>

#include <string>

#include "app/gui/export/run_video.hpp"
#include "bench/gui/bench_gui_support.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/run/run_scene.hpp"

namespace {

using namespace posturelab;

using bench::threadCpuSeconds;

void BM_RenderVideo(benchmark::State& state) {
  if (!bench::ensureWidgetApplication()) return state.SkipWithError("another kind of application object is running");
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  if (!scene) {
    state.SkipWithError(scene.error().c_str());
    return;
  }
  auto ran = runScene(*scene, std::vector<ControllerType>{ControllerType::Feedforward});
  if (!ran) {
    state.SkipWithError(ran.error().c_str());
    return;
  }
  gui::RunVideoSource source{&*scene, {&ran->runs.front()}, ran->world};
  gui::RunVideoOptions options;  // 1280×720, 30 fps, real time
  const char* names[] = {"run.mp4", "run.webm", "frame.png"};
  options.format = state.range(0) == 0 ? gui::RunVideoFormat::Mp4
                   : state.range(0) == 1 ? gui::RunVideoFormat::Webm
                                         : gui::RunVideoFormat::Png;
  QTemporaryDir dir;
  const std::string path = dir.filePath(names[state.range(0)]).toStdString();
  const int frames = options.format == gui::RunVideoFormat::Png ? 1 : gui::runVideoFrameCount(source, options);
  double cpu = 0.0;
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    auto written = gui::writeRunVideo(path, source, options);
    cpu += threadCpuSeconds() - start;
    if (!written) {
      state.SkipWithError(written.error().c_str());
      return;
    }
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["cpu_seconds"] = cpu / iterations;
  state.counters["frame_ms"] = 1e3 * cpu / iterations / frames;
  state.counters["frames"] = frames;
}
BENCHMARK(BM_RenderVideo)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
