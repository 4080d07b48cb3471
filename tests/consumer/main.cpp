// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// posturelab_consumer SCENE: loads the scene through the installed engine, runs it under
/// feedforward control and checks that the posture error stays below 1e-3 rad (the paper's
/// scene tracks its path within ≈ 1e-6 rad on the rigid plant). Exit 0 when it does.

#include <cstdio>
#include <string>

#include "engine/io/scene_json.hpp"
#include "engine/sim/simulation.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: posturelab_consumer SCENE\n");
    return 2;
  }
  auto scene = posturelab::loadSceneFile(argv[1]);
  if (!scene) {
    std::fprintf(stderr, "posturelab_consumer: %s\n", scene.error().c_str());
    return 1;
  }
  auto run = posturelab::simulate(*scene, posturelab::ControllerType::Feedforward);
  if (!run) {
    std::fprintf(stderr, "posturelab_consumer: %s\n", run.error().c_str());
    return 1;
  }
  const double error = run->summary.maxPostureError;
  std::printf("max posture error under feedforward: %.6e rad\n", error);
  if (!(error < 1e-3)) {
    std::fprintf(stderr, "posturelab_consumer: max posture error %.6e rad is not below 1e-3 rad\n",
                 error);
    return 1;
  }
  return 0;
}
