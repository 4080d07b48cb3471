// SPDX-License-Identifier: GPL-3.0-or-later
// The list of posturelab-cli's subcommands (command.hpp): add a line here for a new one.
#include "app/cli/command.hpp"

namespace posturelab::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"ik", "inverse kinematics of the serpenoid arm (paper eq. 5, 6); JSON on stdout", defineIk},
      {"fk", "forward kinematics of a posture: joint angles, joint positions, tip; JSON on stdout",
       defineFk},
      {"validate", "check a scene file; a one-line summary on stdout, or the key and the reason",
       defineValidate},
      {"run", "simulate a scene: a table, or JSON; traces, summary and figures with --out",
       defineRun},
      {"plan", "plan a collision-free posture path from the scene's first waypoint (OMPL)",
       definePlan},
      {"track-tip", "a posture path whose desired tip follows a polyline, through the redundancy",
       defineTrackTip},
      {"retime", "the fastest timing of the path within the motors' torque and speed limits",
       defineRetime},
      {"stability", "the stability map: spectral radius over a Kp x Kv grid per integrator, as CSV",
       defineStability},
      {"sweep", "run a parameter grid of a scene (or one shard of it) into DIR/sweep.csv",
       defineSweep},
      {"sweep-merge", "join the shards DIR/sweep-K-of-N.csv of a sweep into DIR/sweep.csv",
       defineSweepMerge},
      {"export", "write the scene's arm as a MuJoCo model (MJCF) and/or a URDF robot",
       defineExport},
      {"report", "run a scene and write its interactive replay: one HTML file for any browser",
       defineReport},
      {"render", "run a scene and write it as a video (.mp4, .webm), a .gif, or one frame (.png)",
       defineRender},
  };
  return list;
}

}  // namespace posturelab::cli
