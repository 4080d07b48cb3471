// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab.Scene, load_scene, scene_from_dict: scene files as the command line reads them.
#include <filesystem>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "python/bindings.hpp"

namespace posturelab::python {

void bindScene(py::module_& module) {
  // A Python Scene is the scene with the unknown keys of its file (engine/io/scene_file.hpp):
  // to_dict, to_json and save write them back.
  py::class_<SceneFile>(module, "Scene",
                        R"doc(A validated scene: the arm, its path, controller, simulation and obstacles.

The scene file format "posturelab-scene", version 1 (docs/scene-files.md), SI units (m, kg, s,
rad, N·m/rad). Scenes compare equal when their files are the same; they copy and pickle (the
file's text), so they cross processes.

Attributes
----------
name : str
    The scene's name.
links : int
    Number of links n of the arm.

Examples
--------
>>> scene = posturelab.load_scene("scenes/paper.json")
>>> scene.name, scene.links
('Paper scenario', 10)
>>> d = scene.to_dict(); d["controller"]["kp"] = 8.0
>>> posturelab.scene_from_dict(d) == scene
False
)doc")
      .def("to_dict", [](const SceneFile& file) { return jsonToPython(sceneToJson(file)); },
           "The scene as the dict of its file.\n\nReturns\n-------\ndict\n    The file's content "
           "(defaults written out, unknown keys kept), as json.load gives it.")
      .def("to_json", [](const SceneFile& file) { return sceneToJson(file); },
           "The scene file's text.\n\nReturns\n-------\nstr\n    The file as save writes it (2-space "
           "indented JSON).")
      .def(
          "save",
          [](const SceneFile& file, const std::filesystem::path& path) {
            if (auto valid = validateSceneFile(file); !valid) throw py::value_error(valid.error());
            if (auto saved = saveSceneFile(file, path.string()); !saved) throw py::value_error(saved.error());
          },
          py::arg("path"),
          "Writes the scene file atomically.\n\nParameters\n----------\npath : str or os.PathLike\n    "
          "The file; an old one is kept whole on any failure.\n\nRaises\n------\nValueError\n    "
          "The scene is not valid or the file cannot be written (the message names it).")
      .def_property_readonly("name", [](const SceneFile& file) { return file.scene.name; }, "the scene's name")
      .def_property_readonly("links", [](const SceneFile& file) { return file.scene.links(); }, "number of links n")
      .def("__eq__", [](const SceneFile& a, const SceneFile& b) { return a == b; })
      .def("__copy__", [](const SceneFile& file) { return SceneFile(file); })
      .def("__deepcopy__", [](const SceneFile& file, const py::dict&) { return SceneFile(file); }, py::arg("memo"))
      // pickle (processes, Dask workers): the scene file's text, read back by the file reader.
      .def(py::pickle([](const SceneFile& file) { return py::make_tuple(sceneToJson(file)); },
                      [](const py::tuple& state) {
                        if (state.size() != 1 || !py::isinstance<py::str>(state[0]))
                          throw py::value_error("Scene pickle: expected the scene file's text");
                        auto scene = parseSceneFile(state[0].cast<std::string>());
                        if (!scene) throw py::value_error(scene.error());
                        return std::move(scene.value());
                      }))
      .def("__repr__", [](const SceneFile& file) {
        const Scene& scene = file.scene;
        return "<posturelab.Scene '" + scene.name + "': " + std::to_string(scene.links()) + " links, " +
               std::to_string(scene.path.waypoints.size()) + " waypoints, " +
               std::to_string(scene.obstacles.size()) + " obstacles>";
      });

  module.def(
      "load_scene",
      [](const std::filesystem::path& path) {
        auto scene = readSceneFile(path.string());
        if (!scene) throw py::value_error(scene.error());
        return std::move(scene.value());
      },
      py::arg("path"),
      "Reads a scene file. ValueError names the key as a JSON pointer and the reason, as "
      "posturelab-cli validate does.");
  module.def(
      "scene_from_dict",
      [](const py::object& document) {
        auto scene = parseSceneFile(pythonToJson(document));
        if (!scene) throw py::value_error(scene.error());
        return std::move(scene.value());
      },
      py::arg("d"),
      "A scene from the dict of a scene file (as json.load gives it; NumPy arrays allowed). "
      "ValueError names the key as a JSON pointer and the reason.");
  module.def(
      "retime",
      [](const SceneFile& file, std::optional<double> torqueFraction, int grid) {
        // posturelab-cli retime's scene: the time-optimal profile, the fraction, the retimed T.
        if (torqueFraction && !(*torqueFraction > 0.0 && *torqueFraction <= 1.0))
          throw py::value_error("torque_fraction: must be in (0, 1]");
        auto retimed = retimeScene(file.scene, grid, torqueFraction);
        if (!retimed) throw py::value_error(retimed.error());
        SceneFile output = file;
        output.scene.timing.profile = TimingProfile::TimeOptimal;
        output.scene.timing.torqueFraction = torqueFraction.value_or(file.scene.timing.torqueFraction);
        output.scene.timing.duration = retimed->duration;
        if (auto valid = validateSceneFile(output); !valid) throw py::value_error(valid.error());
        return output;
      },
      py::arg("scene"), py::arg("torque_fraction") = py::none(), py::arg("grid") = kDefaultRetimeGrid,
      "The scene with the fastest timing of its path within arm.torque_limit (and arm.speed_limit): "
      "timing {profile: time-optimal, torque_fraction, duration: T}, as posturelab-cli retime writes it. "
      "ValueError when the scene has no limit or the path cannot be timed (the reason names z and the joint).");
}

}  // namespace posturelab::python
