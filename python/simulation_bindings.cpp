// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab.simulate, Run and stability: one run of a scene as `posturelab-cli run` does it.
#include <cstdint>
#include <cstring>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "posturelab/io/run_summary_json.hpp"
#include "posturelab/model/scene_check.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/run/run_scene_cache.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "python/bindings.hpp"

namespace posturelab::python {
namespace {

/// The largest feedforward table simulate keeps between calls on a thread [bytes] (the paper
/// scene's is 0.6 MB, scenes/arm-100.json's 5.2 MB).
constexpr std::uint64_t kKeptTableBytes = std::uint64_t{32} << 20;

/// What posturelab.Run holds: the engine's run and, once asked for, its summary entry.
struct PythonRun {
  SimulationRun run;
  std::string sceneName;
  /// The run's object in summary.json's "runs", made at the first `summary` (a run that is
  /// only looked at through its trace never formats it).
  mutable std::optional<std::string> summaryJson;

  const std::string& summary() const {
    if (!summaryJson) {
      const auto document = nlohmann::ordered_json::parse(runSummaryToJson("", sceneName, {&run}));
      summaryJson = document.at("runs").at(0).dump();
    }
    return *summaryJson;
  }
};

PythonRun makePythonRun(SimulationRun run, const Scene& scene) {
  PythonRun result;
  result.run = std::move(run);
  result.sceneName = scene.name;
  return result;
}

/// The trace as a read-only rows × columns float64 view of the run's own buffer.
py::array traceView(const py::object& self) {
  const PythonRun& holder = self.cast<const PythonRun&>();
  const Trace& trace = holder.run.trace;
  const auto rows = static_cast<py::ssize_t>(trace.rows());
  const auto columns = static_cast<py::ssize_t>(trace.columns());
  const auto itemsize = static_cast<py::ssize_t>(sizeof(double));
  py::array_t<double> view;
  if (rows == 0)
    view = py::array_t<double>(std::vector<py::ssize_t>{0, columns});
  else
    view = py::array_t<double>({rows, columns}, {columns * itemsize, itemsize}, trace.row(0), self);
  view.attr("flags").attr("writeable") = false;
  return view;
}

/// What a pickled Run carries: everything Python reads from it (status, names, message, summary,
/// the trace's rows), format 1: (1, controller, plant, status, steps, message, scene name,
/// summary JSON, links, rows, the trace's row-major float64 bytes).
py::tuple runState(const PythonRun& holder) {
  const SimulationRun& run = holder.run;
  const Trace& trace = run.trace;
  const std::size_t bytes = static_cast<std::size_t>(trace.rows()) * static_cast<std::size_t>(trace.columns()) * sizeof(double);
  return py::make_tuple(1, std::string(toString(run.controller)), std::string(toString(run.plant)),
                        static_cast<int>(run.outcome.status), run.steps, run.outcome.message, holder.sceneName,
                        holder.summary(), trace.links(), trace.rows(),
                        py::bytes(reinterpret_cast<const char*>(trace.rows() > 0 ? trace.row(0) : nullptr), bytes));
}

PythonRun runFromState(const py::tuple& state) {
  if (state.size() != 11 || state[0].cast<int>() != 1)
    throw py::value_error("Run pickle: not a posturelab.Run of this format (format 1, 11 fields)");
  PythonRun holder;
  SimulationRun& run = holder.run;
  run.controller = controllerFromName(state[1].cast<std::string>());
  run.plant = plantFromName(state[2].cast<std::string>());
  const int status = state[3].cast<int>();
  if (status < static_cast<int>(RunStatus::Ok) || status > static_cast<int>(RunStatus::Cancelled))
    throw py::value_error("Run pickle: unknown status " + std::to_string(status));
  run.outcome.status = static_cast<RunStatus>(status);
  run.steps = state[4].cast<int>();
  run.outcome.message = state[5].cast<std::string>();
  holder.sceneName = state[6].cast<std::string>();
  holder.summaryJson = state[7].cast<std::string>();
  const int links = state[8].cast<int>();
  const int rows = state[9].cast<int>();
  const std::string values = state[10].cast<std::string>();
  if (links < 1 || links > kMaxSceneLinks || rows < 0)
    throw py::value_error("Run pickle: a trace of " + std::to_string(rows) + " rows of " + std::to_string(links) + " links");
  run.trace = Trace(links, rows);
  const std::size_t rowBytes = static_cast<std::size_t>(run.trace.columns()) * sizeof(double);
  if (values.size() != rowBytes * static_cast<std::size_t>(rows))
    throw py::value_error("Run pickle: the trace's bytes do not fill its rows");
  for (int k = 0; k < rows; ++k)
    std::memcpy(run.trace.appendRowUnset(), values.data() + rowBytes * static_cast<std::size_t>(k), rowBytes);
  return holder;
}

}  // namespace

void bindSimulation(py::module_& module) {
  py::class_<PythonRun>(module, "Run", R"doc(One simulation run (posturelab.simulate): how it ended, its summary, its trace.

Runs pickle (status, names, message, summary and every trace row), so they cross processes.
In Jupyter a run shows its summary as a table; run.plot() draws the paper's Fig. 6 and 7
panels (matplotlib) and run.trace_frame() gives the trace as a pandas DataFrame.

Attributes
----------
status : str
    "ok", "diverged", "collision" or "cancelled".
controller, plant : str
    The controller and plant it ran with.
steps : int
    Control steps taken (N when ok, the stopping step otherwise).
message : str
    What happened and where (empty when ok).
summary : dict
    The run's entry of summary.json (errors in rad and m, torques in N·m, times in s).
columns : list of str
    The trace CSV's header (docs/trace-files.md).
trace : numpy.ndarray
    float64 (rows, columns), one row per control step, read-only, no copy.

Examples
--------
>>> run = posturelab.simulate(posturelab.load_scene("scenes/paper.json"))
>>> run.trace[:, run.columns.index("posture_error")].max()  # rad
)doc")
      .def_property_readonly("status", [](const PythonRun& r) { return std::string(toString(r.run.outcome.status)); },
                             "ok, diverged, collision or cancelled")
      .def_property_readonly("controller", [](const PythonRun& r) { return std::string(toString(r.run.controller)); })
      .def_property_readonly("plant", [](const PythonRun& r) { return std::string(toString(r.run.plant)); })
      .def_property_readonly("steps", [](const PythonRun& r) { return r.run.steps; })
      .def_property_readonly("message", [](const PythonRun& r) { return r.run.outcome.message; },
                             "what happened and where (empty when ok)")
      .def_property_readonly("summary", [](const PythonRun& r) { return jsonToPython(r.summary()); },
                             "the run's entry of summary.json as a dict (the same keys and numbers)")
      .def_property_readonly("columns", [](const PythonRun& r) { return r.run.trace.header(); },
                             "the trace CSV's header as a list of column names")
      .def_property_readonly("trace", &traceView,
                             "the trace as a read-only float64 array, one row per trace row "
                             "(a view of the run's memory, no copy)")
      .def(py::pickle(&runState, &runFromState))
      .def("__repr__", [](const PythonRun& r) {
        return "<posturelab.Run " + std::string(toString(r.run.controller)) + " on " + std::string(toString(r.run.plant)) + ": " +
               std::string(toString(r.run.outcome.status)) + ", " + std::to_string(r.run.steps) + " steps>";
      });

  module.def(
      "simulate",
      [](const SceneFile& file, const std::string& controller, const std::optional<std::string>& plant,
         const py::object& progress) {
        const Scene& scene = file.scene;
        const ControllerType type = controllerFromName(controller);
        RunSceneOptions options;
        if (plant) options.plantType = plantFromName(*plant);
        // One cache per calling thread: simulating the same scene again (a loop, a notebook cell
        // run twice, a gain study) reuses its collision World and, while the arm, path, timing and
        // dt stay, its feedforward table (engine/run/run_scene_cache.hpp); every run is simulated
        // anew (no kept motions) and gives the same numbers. A table over kKeptTableBytes is
        // built for the call and freed, not kept.
        thread_local RunSceneCache cache;
        if (FeedforwardTable::bytes(scene.links(), controlSteps(scene)) <= kKeptTableBytes) {
          options.cache = &cache;
          options.reuseMotions = false;
        }
        InterruptCheck interrupt(progress);
        options.control.cancel = &interrupt.cancel();
        options.control.progress = [&interrupt](long long step, long long steps) { interrupt.poll(step, steps); };
        std::optional<Result<SimulationRun>> run;
        {
          py::gil_scoped_release release;
          run.emplace(runScene(scene, type, options));
        }
        interrupt.raiseIfInterrupted();
        if (!*run) throw py::value_error(run->error());
        return makePythonRun(std::move(run->value()), scene);
      },
      py::arg("scene"), py::arg("controller") = "feedforward", py::arg("plant") = py::none(),
      py::arg("progress") = py::none(),
      "Runs the scene under one controller (feedforward, pd, open-loop, computed-torque) on its "
      "plant or on `plant` (rigid, box2d), with its obstacles watched for collisions, exactly as "
      "posturelab-cli run does. The GIL is released; Ctrl+C cancels (KeyboardInterrupt). "
      "`progress(step, steps)`, if given, is called every 256 control steps and at the end; an "
      "exception it raises stops the run and is raised by simulate.");

  module.def(
      "stability",
      [](const SceneFile& file, const std::optional<std::string>& controller, const std::optional<std::string>& plant) {
        const Scene& scene = file.scene;
        const ControllerType type = controller ? controllerFromName(*controller) : scene.controller.type;
        const std::optional<PlantType> plantType = plant ? std::optional(plantFromName(*plant)) : std::nullopt;
        const auto estimate = estimateSceneStability(scene, type, plantType);
        if (!estimate) throw py::value_error(estimate.error());
        return estimate->spectralRadius;
      },
      py::arg("scene"), py::arg("controller") = py::none(), py::arg("plant") = py::none(),
      "Spectral radius of the scene's sampled closed loop at the start posture (the run's "
      "spectral_radius; > 1 means small errors grow every step). Default: the scene's controller.");
}

}  // namespace posturelab::python
