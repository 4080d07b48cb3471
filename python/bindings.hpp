// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Python module `posturelab` (pybind11): one registration function per group of the API,
/// and what the groups share. Every engine failure reaches Python as ValueError with the
/// engine's one-line message (JSON pointers for scenes, as the command line prints them).

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::python {

namespace py = pybind11;

/// Scene, load_scene, scene_from_dict.
void bindScene(py::module_& module);
/// simulate, Run, stability.
void bindSimulation(py::module_& module);
/// ik, fk.
void bindKinematics(py::module_& module);
/// plan.
void bindPlanning(py::module_& module);
/// sweep.
void bindSweep(py::module_& module);

/// A JSON text as Python objects (json.loads: dict, list, float, int, str, bool, None).
py::object jsonToPython(const std::string& text);
/// Python objects as JSON text (json.dumps, NaN refused; NumPy arrays and scalars as lists and
/// numbers). Raises TypeError/ValueError from json for anything else.
std::string pythonToJson(const py::handle& value);

/// Names of controllers and plants as Python passes them; ValueError listing the accepted ones.
ControllerType controllerFromName(const std::string& name);
PlantType plantFromName(const std::string& name);

/// Runs `work(cancel)` on a worker thread with the GIL released, while the calling thread checks
/// for Ctrl+C (PyErr_CheckSignals) every `pollSeconds`; on a signal it sets `cancel`, waits for
/// the work to stop and raises the signal's exception (KeyboardInterrupt).
void runInterruptibly(const std::function<void(const std::atomic<bool>& cancel)>& work,
                      double pollSeconds = 0.05);

/// Checks for Ctrl+C from inside engine work whose GIL was released (a progress hook on the
/// calling thread): takes the GIL, calls the user's progress callable (if any) with
/// (done, total), then PyErr_CheckSignals; on a signal or an exception of the callable it sets
/// `cancel` and keeps the exception, which raiseIfInterrupted() raises after the work returned.
class InterruptCheck {
 public:
  /// @param progress None or a callable taking (done, total).
  explicit InterruptCheck(py::object progress = py::none()) : progress_(std::move(progress)) {}
  /// Call from the hook (GIL not held); returns true once interrupted.
  bool poll(long long done, long long total);
  /// After the work, with the GIL held: raises the kept exception if interrupted.
  void raiseIfInterrupted();
  const std::atomic<bool>& cancel() const { return cancel_; }

 private:
  py::object progress_;
  std::atomic<bool> cancel_{false};
  bool interrupted_ = false;
  std::optional<py::error_already_set> error_;
};

}  // namespace posturelab::python
