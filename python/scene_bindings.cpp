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
                        "A validated scene (scene file format \"posturelab-scene\", version 1). Build one "
                        "with load_scene(path) or scene_from_dict(d); to_dict() gives the file's content.")
      .def("to_dict", [](const SceneFile& file) { return jsonToPython(sceneToJson(file)); },
           "The scene as the dict of its file (defaults written out, unknown keys kept).")
      .def("to_json", [](const SceneFile& file) { return sceneToJson(file); },
           "The scene file's text (2-space indented JSON).")
      .def(
          "save",
          [](const SceneFile& file, const std::filesystem::path& path) {
            if (auto valid = validateSceneFile(file); !valid) throw py::value_error(valid.error());
            if (auto saved = saveSceneFile(file, path.string()); !saved) throw py::value_error(saved.error());
          },
          py::arg("path"), "Writes the scene file atomically (old file kept on any failure).")
      .def_property_readonly("name", [](const SceneFile& file) { return file.scene.name; })
      .def_property_readonly("links", [](const SceneFile& file) { return file.scene.links(); }, "number of links n")
      .def("__eq__", [](const SceneFile& a, const SceneFile& b) { return a == b; })
      .def("__copy__", [](const SceneFile& file) { return SceneFile(file); })
      .def("__deepcopy__", [](const SceneFile& file, const py::dict&) { return SceneFile(file); }, py::arg("memo"))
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
