// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// posturelab_consumer SCENE: loads the scene through the installed engine, runs it under
/// feedforward control and checks that the run ends ok with a max posture error below 1e-3 rad
/// (the paper scene at its 5 ms step on the rigid plant: 8.95e-4 rad, as
/// `posturelab-cli run scenes/paper.json --controller feedforward` prints it). Exit 0 when it does.

#include <cstdio>
#include <string>

#include <posturelab/io/scene_json.hpp>
#include <posturelab/sim/simulation.hpp>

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
  if (run->outcome.status != posturelab::RunStatus::Ok) {
    std::fprintf(stderr, "posturelab_consumer: the run did not end ok: %s\n", run->outcome.message.c_str());
    return 1;
  }
  const double error = run->summary.maxPostureError;
  std::printf("max posture error under feedforward: %.6e rad\n", error);
  if (!(error > 0.0 && error < 1e-3)) {
    std::fprintf(stderr, "posturelab_consumer: max posture error %.6e rad is not in (0, 1e-3) rad\n",
                 error);
    return 1;
  }
  return 0;
}
