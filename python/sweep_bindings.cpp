// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab.sweep: a parameter sweep, the table of `posturelab-cli sweep` as NumPy columns.
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_runner.hpp"
#include "posturelab/batch/sweep_table.hpp"
#include "python/bindings.hpp"

namespace posturelab::python {
namespace {

constexpr ControllerType kAllControllers[] = {ControllerType::OpenLoop, ControllerType::Pd,
                                              ControllerType::Feedforward, ControllerType::ComputedTorque};

bool isNumber(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return false;
  return py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
         py::hasattr(value, "dtype");  // NumPy scalars
}

/// One axis from a Python value: a SPEC string ("1:8:16", "euler,rk4") or a sequence of values.
SweepAxis axisOf(const std::string& pointer, const py::handle& values) {
  Result<SweepAxis> axis = fail("");
  if (py::isinstance<py::str>(values)) {
    axis = parseSweepAxis(pointer, values.cast<std::string>());
  } else {
    const py::list items = py::list(py::iter(values));
    bool numbers = items.size() > 0;
    for (const auto& item : items) numbers = numbers && isNumber(item);
    if (numbers) {
      std::vector<double> list;
      for (const auto& item : items) list.push_back(item.cast<double>());
      axis = sweepAxisOfNumbers(pointer, list);
    } else {
      std::string spec;
      for (const auto& item : items) {
        std::string word = py::isinstance<py::bool_>(item) ? (item.cast<bool>() ? "true" : "false")
                                                           : py::str(item).cast<std::string>();
        if (word.find(',') != std::string::npos) throw py::value_error(pointer + ": a value may not contain ','");
        spec += (spec.empty() ? "" : ",") + word;
      }
      axis = parseSweepAxis(pointer, spec);
    }
  }
  if (!axis) throw py::value_error(axis.error());
  return std::move(axis.value());
}

std::vector<ControllerType> controllersOf(const py::handle& controller, const Scene& scene) {
  if (controller.is_none()) return {scene.controller.type};
  if (py::isinstance<py::str>(controller)) {
    const std::string name = controller.cast<std::string>();
    if (name == "all") return {std::begin(kAllControllers), std::end(kAllControllers)};
    return {controllerFromName(name)};
  }
  std::vector<ControllerType> list;
  for (const auto& item : controller) list.push_back(controllerFromName(py::str(item).cast<std::string>()));
  if (list.empty()) throw py::value_error("controller: an empty list");
  return list;
}

/// A column of labels: float64 when every one is a number, else str.
py::array labelColumn(const std::vector<SweepRow>& rows, std::size_t axis) {
  std::vector<double> numbers;
  for (const SweepRow& row : rows) {
    const std::string& label = row.values[axis];
    char* end = nullptr;
    const double value = std::strtod(label.c_str(), &end);
    if (label.empty() || end != label.c_str() + label.size()) {
      py::list words;
      for (const SweepRow& r : rows) words.append(r.values[axis]);
      return py::module_::import("numpy").attr("array")(words, py::arg("dtype") = "str");
    }
    numbers.push_back(value);
  }
  return py::array_t<double>(static_cast<py::ssize_t>(numbers.size()), numbers.data());
}

template <class Field>
py::array numberColumn(const std::vector<SweepRow>& rows, Field field) {
  std::vector<double> values;
  for (const SweepRow& row : rows) values.push_back(field(row));
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

template <class Field>
py::array wordColumn(const std::vector<SweepRow>& rows, Field field) {
  py::list words;
  for (const SweepRow& row : rows) words.append(std::string(field(row)));
  return py::module_::import("numpy").attr("array")(words, py::arg("dtype") = "str");
}

/// The sweep of `vary` (`{pointer: values}`, first key slowest, or `[(pointer, values), …]`) over
/// the scene with the controllers and plant as Python names them.
SweepDefinition definitionOf(const SceneFile& file, const py::object& vary, const py::object& controller,
                             const std::optional<std::string>& plant) {
  const Scene& scene = file.scene;
  SweepDefinition definition;
  definition.base = SceneFile(scene, file.form);  // the file's form, without its unknown keys
  definition.sceneLabel = scene.name;
  // vary: {pointer: values} (first key slowest) or [(pointer, values), …]
  const py::object items = py::isinstance<py::dict>(vary) ? vary.attr("items")() : vary;
  for (const auto& item : items) {
    const py::tuple pair = py::tuple(py::reinterpret_borrow<py::object>(item));
    if (pair.size() != 2) throw py::value_error("vary: expected {pointer: values} or [(pointer, values), …]");
    definition.axes.push_back(axisOf(pair[0].cast<std::string>(), pair[1]));
  }
  definition.controllers = controllersOf(controller, scene);
  if (plant) definition.plant = plantFromName(*plant);
  return definition;
}

}  // namespace

void bindSweep(py::module_& module) {
  module.def(
      "sweep",
      [](const SceneFile& file, const py::object& vary, const py::object& controller,
         const std::optional<std::string>& plant, int jobs, const std::optional<std::string>& shard,
         const py::object& progress) {
        SweepDefinition definition = definitionOf(file, vary, controller, plant);
        SweepRunOptions options;
        if (jobs < 0) throw py::value_error("jobs: must be ≥ 0 (0 = the cores)");
        options.jobs = jobs;
        if (shard) {
          const auto parsed = parseSweepShard(*shard);
          if (!parsed) throw py::value_error("shard: " + parsed.error());
          options.shard = *parsed;
        }
        std::optional<Result<SweepRunResult>> result;
        std::optional<Result<SweepGrid>> grid;
        InterruptCheck interrupt(progress);
        options.control.cancel = &interrupt.cancel();
        options.progressSeconds = 0.05;
        options.control.progress = [&interrupt](long long done, long long total) { interrupt.poll(done, total); };
        {
          py::gil_scoped_release release;
          grid.emplace(SweepGrid::create(std::move(definition)));
          if (grid->ok()) result.emplace(runSweep(grid->value(), options));
        }
        interrupt.raiseIfInterrupted();
        if (!grid->ok()) throw py::value_error(grid->error());
        if (!result->ok()) throw py::value_error(result->error());
        const SweepGrid& g = grid->value();
        const std::vector<SweepRow>& rows = (*result)->rows;

        py::dict table;
        std::vector<long long> runs;
        for (const SweepRow& row : rows) runs.push_back(row.run);
        table["run"] = py::array_t<long long>(static_cast<py::ssize_t>(runs.size()), runs.data());
        for (std::size_t a = 0; a < g.definition().axes.size(); ++a)
          table[py::str(g.definition().axes[a].pointer)] = labelColumn(rows, a);
        table["controller"] = wordColumn(rows, [](const SweepRow& r) { return toString(r.controller); });
        table["plant"] = wordColumn(rows, [](const SweepRow& r) { return r.plant; });
        table["status"] = wordColumn(rows, [](const SweepRow& r) { return toString(r.status); });
        std::vector<long long> steps;
        for (const SweepRow& row : rows) steps.push_back(row.steps);
        table["steps"] = py::array_t<long long>(static_cast<py::ssize_t>(steps.size()), steps.data());
        table["max_posture_error"] = numberColumn(rows, [](const SweepRow& r) { return r.summary.maxPostureError; });
        table["rms_posture_error"] = numberColumn(rows, [](const SweepRow& r) { return r.summary.rmsPostureError; });
        table["max_tip_error"] = numberColumn(rows, [](const SweepRow& r) { return r.summary.maxTipError; });
        table["rms_tip_error"] = numberColumn(rows, [](const SweepRow& r) { return r.summary.rmsTipError; });
        table["max_abs_torque"] = numberColumn(rows, [](const SweepRow& r) { return r.summary.maxAbsTorque; });
        table["spectral_radius"] = numberColumn(rows, [](const SweepRow& r) {
          return r.spectralRadius.value_or(std::numeric_limits<double>::quiet_NaN());
        });
        table["sim_seconds"] = numberColumn(rows, [](const SweepRow& r) { return r.simSeconds; });
        return table;
      },
      py::arg("scene"), py::arg("vary"), py::arg("controller") = py::none(), py::arg("plant") = py::none(),
      py::arg("jobs") = 0, py::arg("shard") = py::none(), py::arg("progress") = py::none(),
      "Runs a parameter sweep as posturelab-cli sweep does: `vary` maps JSON pointers of the scene "
      "to values (a SPEC string 'a:b:n', 'a:b:n:log', 'v1,v2' or a sequence), the first varying "
      "slowest; controller is a name, 'all' or a list (default: the scene's); jobs worker threads "
      "(0 = the cores); shard 'K/N'. Returns the sweep table as a dict of NumPy columns (the "
      "columns of sweep.csv; spectral_radius NaN where not estimated). Ctrl+C cancels; "
      "`progress(done, total)` is called about every 50 ms and at the end.");

  module.def(
      "_sweep_runs",
      [](const SceneFile& file, const py::object& vary, const py::object& controller,
         const std::optional<std::string>& plant) {
        SweepDefinition definition = definitionOf(file, vary, controller, plant);
        std::optional<Result<SweepGrid>> grid;
        {
          py::gil_scoped_release release;
          grid.emplace(SweepGrid::create(std::move(definition)));
        }
        if (!grid->ok()) throw py::value_error(grid->error());
        return grid->value().runs();
      },
      py::arg("scene"), py::arg("vary"), py::arg("controller") = py::none(), py::arg("plant") = py::none(),
      "The number of runs of a sweep (grid points × controllers), every grid point checked as "
      "sweep checks it (ValueError naming the pointer and value); nothing is run.");
}

}  // namespace posturelab::python
