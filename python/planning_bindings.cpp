// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab.plan: a collision-free posture path, as `posturelab-cli plan --out` writes it.
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "posturelab/planning/posture_planner.hpp"
#include "python/bindings.hpp"

namespace posturelab::python {

void bindPlanning(py::module_& module) {
  module.def(
      "plan",
      [](const SceneFile& file, const std::optional<Eigen::Vector2d>& goalTip,
         const std::optional<Eigen::Vector3d>& goalPosture, long long seed, double timeLimit) {
        const Scene& scene = file.scene;
        if (goalTip.has_value() == goalPosture.has_value())
          throw py::value_error("plan: give exactly one of goal_tip=(x, y) and goal_posture=(a1, a2, alpha0)");
        if (seed < 0 || seed > 4294967295LL) throw py::value_error("seed: must be in 0 … 4294967295");
        if (!(timeLimit > 0.0)) throw py::value_error("time_limit: must be > 0");
        PlanRequest request;
        request.start = scene.path.waypoints.front();
        if (goalTip) request.goal = *goalTip;
        else request.goal = Posture(*goalPosture);
        request.seed = static_cast<std::uint64_t>(seed);
        request.timeLimit = timeLimit;
        seedPlannerProcess(request.seed);
        std::optional<Result<PlanResult>> plan;
        runInterruptibly([&](const std::atomic<bool>& cancel) {
          PlanRequest cancellable = request;
          cancellable.control.cancel = &cancel;
          plan.emplace(planPosturePath(scene, cancellable));
        });
        if (!*plan) throw py::value_error(plan->error());
        SceneFile planned = file;  // the unknown keys go along, as plan --out writes them
        planned.scene.path.waypoints = (*plan)->waypoints;
        planned.scene.path.interpolation = (*plan)->interpolation;
        return planned;
      },
      py::arg("scene"), py::arg("goal_tip") = py::none(), py::arg("goal_posture") = py::none(),
      py::arg("seed") = 0, py::arg("time_limit") = 5.0,
      "Plans a collision-free posture path from the scene's first waypoint to a tip position "
      "(x, y) [m] or a posture (a1, a2, alpha0) [rad] (OMPL RRT-Connect, seeded: reproducible), "
      "as posturelab-cli plan does; returns the scene with the planned waypoints. The GIL is "
      "released; Ctrl+C cancels. ValueError when no path is found.");
}

}  // namespace posturelab::python
